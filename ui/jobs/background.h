// One computation on its own worker thread, seen from the UI thread: start() hands it a function
// of immutable inputs (captured by value: a shared_ptr<const Device>, a Design copy), finished()
// is a lock-free check once a frame, take() moves the result out.
//
// The UI thread never waits for the worker. cancel() only flips the token; reset() (and start()
// over a running task) cancels and *retires* the worker: its result is dropped, and its thread is
// joined later, once it has finished (the next start() or reset() collects it; a finished thread
// is past its last statement, so that join returns at once). Only the destructor, at shutdown,
// joins a retired worker that is still running, after cancelling it: the function sees the token
// at its next checkpoint (the analyses check it between directions, parts and screws).
//
// The pattern of core/optim/design_job.h and core/export/export_job.h for work that has no
// progress to report: the insertion-direction map, the rattle / tool-access analysis, autosave.
#pragma once

#include "core/optim/cancel_token.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace mw::ui {

template <typename R>
class BackgroundTask {
public:
  BackgroundTask() = default;
  ~BackgroundTask() {
    reset();
    for (Worker& w : retired_) w.thread.join(); // shutdown only: every one of them is cancelled
  }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  // Starts `fn` on a new thread; a task still running is cancelled and retired first.
  void start(std::function<R(const CancelToken&)> fn) {
    reset();
    current_.state = std::make_shared<State>();
    current_.thread = std::thread([st = current_.state, fn = std::move(fn)] {
      st->result.emplace(fn(st->token));
      st->done.store(true, std::memory_order_release);
    });
  }
  bool active() const { return current_.state != nullptr; } // started and not yet taken
  bool running() const { return current_.state && !current_.state->done.load(std::memory_order_acquire); }
  bool finished() const { return current_.state && current_.state->done.load(std::memory_order_acquire); }
  // After finished(): the result; the task becomes inactive.
  R take() {
    current_.thread.join(); // done: the thread is past its last statement
    R r = std::move(*current_.state->result);
    current_ = Worker{};
    return r;
  }
  void cancel() {
    if (current_.state) current_.state->token.cancel();
  }
  // Cancels and drops any result, without waiting: the worker is retired (see above).
  void reset() {
    collectRetired();
    if (!current_.state) return;
    current_.state->token.cancel();
    retired_.push_back(std::move(current_));
    current_ = Worker{};
  }
  // Retired workers that have not finished yet (a new task that must not overlap an old one, such
  // as a write to the same file, waits for none).
  size_t retiredRunning() const {
    return size_t(std::count_if(retired_.begin(), retired_.end(), [](const Worker& w) {
      return !w.state->done.load(std::memory_order_acquire);
    }));
  }

private:
  struct State {
    CancelToken token;
    std::optional<R> result;
    std::atomic<bool> done{false};
  };
  struct Worker {
    std::shared_ptr<State> state; // shared with the thread, which may outlive its retirement
    std::thread thread;
  };
  // Joins the retired workers that have finished (immediately: they are past their last statement).
  void collectRetired() {
    for (size_t i = 0; i < retired_.size();) {
      if (retired_[i].state->done.load(std::memory_order_acquire)) {
        retired_[i].thread.join();
        retired_.erase(retired_.begin() + long(i));
      } else {
        ++i;
      }
    }
  }
  Worker current_;
  std::vector<Worker> retired_;
};

} // namespace mw::ui
