// A small JSON value, reader and writer, written for the interchange format.
// Why our own: exact control of error messages (line, column, field), of non-finite numbers
// (NaN/Infinity are read so that the field check can name them), of nesting depth, and of the
// output bytes (shortest round-trip numbers, stable key order) that determinism tests compare.
#pragma once

#include "core/base/result.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mw::json {

enum class Type { Null, Bool, Number, String, Array, Object };

const char* typeName(Type t);

class Value {
public:
  using Array = std::vector<Value>;
  using Member = std::pair<std::string, Value>;
  using Object = std::vector<Member>; // insertion order is kept: output is stable

  Value() = default;
  Value(std::nullptr_t) {}
  Value(bool b) : type_(Type::Bool), bool_(b) {}
  Value(double d) : type_(Type::Number), num_(d) {}
  Value(int i) : type_(Type::Number), num_(i) {}
  Value(int64_t i) : type_(Type::Number), num_(double(i)) {}
  Value(uint64_t i) : type_(Type::Number), num_(double(i)) {}
  Value(const char* s) : type_(Type::String), str_(s) {}
  Value(std::string s) : type_(Type::String), str_(std::move(s)) {}
  static Value array() {
    Value v;
    v.type_ = Type::Array;
    return v;
  }
  static Value object() {
    Value v;
    v.type_ = Type::Object;
    return v;
  }

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::Null; }
  bool isBool() const { return type_ == Type::Bool; }
  bool isNumber() const { return type_ == Type::Number; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }

  bool asBool() const { return bool_; }
  double asNumber() const { return num_; }
  const std::string& asString() const { return str_; }
  const Array& items() const { return arr_; }
  Array& items() { return arr_; }
  const Object& members() const { return obj_; }
  size_t size() const { return type_ == Type::Array ? arr_.size() : obj_.size(); }
  const Value& operator[](size_t i) const { return arr_[i]; }

  // Object lookup; nullptr when absent (or when this is not an object).
  const Value* find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key) != nullptr; }

  // Builders.
  Value& push(Value v);
  Value& set(std::string key, Value v); // replaces an existing key

private:
  Type type_ = Type::Null;
  bool bool_ = false;
  double num_ = 0.0;
  std::string str_;
  Array arr_;
  Object obj_;
};

struct ParseOptions {
  size_t maxDepth = 200;                // deeper nesting is refused (protects the stack)
  size_t maxBytes = 256u * 1024 * 1024; // larger input is refused before parsing
  bool allowNonFinite = true;           // read NaN/Infinity so field checks can name them
};

// Parses a whole document; the message names line and column.
Result<Value> parse(std::string_view text, const ParseOptions& opt = {});

struct WriteOptions {
  int indent = 1;      // spaces per level; 0 writes one line
  int inlineDepth = 2; // arrays of numbers nested at most this deep are written on one line
};

std::string write(const Value& v, const WriteOptions& opt = {});

// Shortest decimal text that reads back to exactly d (std::to_chars). Non-finite values are
// written as null: JSON has no NaN.
std::string formatNumber(double d);

} // namespace mw::json
