// Fallible operations return a Status or a Result<T> carrying a human-readable message.
#pragma once

#include "core/base/assert.h"

#include <optional>
#include <string>
#include <utility>

namespace mw {

// Why an operation failed; the command line maps these to exit codes (docs/architecture.md).
enum class ErrorKind {
  None,
  BadInput,   // the user's file or value is wrong: exit 2
  Io,         // a file could not be read or written: exit 2
  Infeasible, // the input is well-formed but can never give a valid design: exit 2
  Cancelled,  // the user stopped the job
  Internal,   // a library (CGAL, ...) failed where it should not
};

class [[nodiscard]] Status {
public:
  Status() = default;
  static Status ok() { return Status(); }
  static Status error(ErrorKind kind, std::string message) { return Status(kind, std::move(message)); }
  static Status badInput(std::string message) { return Status(ErrorKind::BadInput, std::move(message)); }

  bool isOk() const { return kind_ == ErrorKind::None; }
  explicit operator bool() const { return isOk(); }
  ErrorKind kind() const { return kind_; }
  const std::string& message() const { return message_; }

private:
  Status(ErrorKind kind, std::string message) : kind_(kind), message_(std::move(message)) {}
  ErrorKind kind_ = ErrorKind::None;
  std::string message_;
};

template <typename T>
class [[nodiscard]] Result {
public:
  Result(T value) : value_(std::move(value)) {}
  Result(Status status) : status_(std::move(status)) {
    MW_ASSERT(!status_.isOk(), "Result from an ok Status");
  }

  bool isOk() const { return value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Status& status() const { return status_; }
  const std::string& message() const { return status_.message(); }

  T& value() & {
    MW_ASSERT(value_.has_value(), "value() of a failed Result");
    return *value_;
  }
  const T& value() const& {
    MW_ASSERT(value_.has_value(), "value() of a failed Result");
    return *value_;
  }
  T&& value() && {
    MW_ASSERT(value_.has_value(), "value() of a failed Result");
    return std::move(*value_);
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

private:
  std::optional<T> value_;
  Status status_;
};

} // namespace mw
