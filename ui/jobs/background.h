// One computation on its own worker thread, seen from the UI thread: start() hands it a function
// of immutable inputs (captured by value: a shared_ptr<const Device>, a Design copy), finished()
// is a lock-free check once a frame, take() moves the result out. The UI never waits for it; the
// destructor cancels the token and joins, which the function sees at its next checkpoint (the
// analyses here run a few milliseconds, so joining is short).
//
// The pattern of core/optim/design_job.h and core/export/export_job.h for work that has no
// progress to report: the insertion-direction map, the rattle / tool-access analysis, autosave.
#pragma once

#include "core/optim/cancel_token.h"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

namespace mw::ui {

template <typename R>
class BackgroundTask {
public:
  BackgroundTask() = default;
  ~BackgroundTask() { reset(); }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  // Starts `fn` on a new thread; a task still running is cancelled and joined first.
  void start(std::function<R(const CancelToken&)> fn) {
    reset();
    state_ = std::make_unique<State>();
    State* st = state_.get();
    worker_ = std::thread([st, fn = std::move(fn)] {
      st->result.emplace(fn(st->token));
      st->done.store(true, std::memory_order_release);
    });
  }
  bool active() const { return state_ != nullptr; } // started and not yet taken
  bool running() const { return state_ && !state_->done.load(std::memory_order_acquire); }
  bool finished() const { return state_ && state_->done.load(std::memory_order_acquire); }
  // After finished(): the result; the task becomes inactive.
  R take() {
    if (worker_.joinable()) worker_.join(); // done: the thread is past its last statement
    R r = std::move(*state_->result);
    state_.reset();
    return r;
  }
  void cancel() {
    if (state_) state_->token.cancel();
  }
  // Cancels, joins and drops any result.
  void reset() {
    cancel();
    if (worker_.joinable()) worker_.join();
    state_.reset();
  }

private:
  struct State {
    CancelToken token;
    std::optional<R> result;
    std::atomic<bool> done{false};
  };
  std::unique_ptr<State> state_;
  std::thread worker_;
};

} // namespace mw::ui
