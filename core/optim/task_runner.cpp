#include "core/optim/task_runner.h"

#include <chrono>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace mw {

namespace {

// Polls `done` for up to `micros` before the caller falls back to blocking. The optimizer's blocks
// last about a millisecond and the gap between two is a few microseconds, while waking a sleeping
// thread costs tens of microseconds (more in a VM): without this, the threads spent a tenth of the
// run being woken. Yields between polls, so a pool larger than the machine still progresses.
template <class Done>
bool spinUntil(Done done, int micros) {
  if (micros <= 0) return done();
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(micros);
  for (int round = 0;; ++round) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#endif
    }
    if (std::chrono::steady_clock::now() >= until) return done();
    if (round % 4 == 3) std::this_thread::yield();
  }
}

} // namespace

ThreadPool::ThreadPool(int threads, int spinMicros) : spinMicros_(spinMicros) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_.store(true);
    aside_.reset(); // not taken: it runs, if at all, when its owner waits for it
    asideQueued_.store(false);
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

// Dynamic assignment: tasks differ in cost (the optimizer's chains do), so a fixed deal would leave
// one thread waiting for the other.
void ThreadPool::runTasks() {
  for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) (*task_)(i);
}

void AsideTask::wait() {
  if (claim()) {
    run();
    return;
  }
  std::unique_lock<std::mutex> lock(m_);
  done_.wait(lock, [&] { return state_ == State::Done; });
}

void AsideTask::drop() {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (state_ == State::Queued) {
      state_ = State::Done;
      return;
    }
  }
  wait();
}

bool AsideTask::claim() {
  std::lock_guard<std::mutex> lock(m_);
  if (state_ != State::Queued) return false;
  state_ = State::Running;
  return true;
}

void AsideTask::run() {
  work_();
  std::lock_guard<std::mutex> lock(m_);
  state_ = State::Done;
  done_.notify_all();
}

std::shared_ptr<AsideTask> ThreadPool::runAside(std::function<void()> work) {
  auto t = std::make_shared<AsideTask>(std::move(work));
  if (workers_.empty()) return t; // runs when waited for
  {
    std::lock_guard<std::mutex> lock(m_);
    aside_ = t;
    asideQueued_.store(true);
  }
  start_.notify_all();
  return t;
}

// A worker joins every batch it was counted in (pending_), and takes a queued aside task only
// between batches; batches set up while it runs one do not count it.
void ThreadPool::workerLoop() {
  uint64_t seen = 0;
  auto woken = [&] {
    return stop_.load() || generation_.load(std::memory_order_acquire) != seen || asideQueued_.load();
  };
  while (true) {
    if (!spinUntil(woken, spinMicros_)) {
      std::unique_lock<std::mutex> lock(m_);
      start_.wait(lock, woken);
    }
    std::shared_ptr<AsideTask> aside;
    {
      std::lock_guard<std::mutex> lock(m_);
      if (generation_.load(std::memory_order_acquire) != seen) {
        seen = generation_.load(std::memory_order_acquire);
      } else if (aside_) {
        aside = std::move(aside_);
        asideQueued_.store(false);
        if (aside->claim()) {
          ++asideWorkers_;
        } else {
          aside.reset(); // its owner ran or dropped it already
        }
        if (!aside) continue;
      } else if (stop_.load()) {
        return;
      } else {
        continue;
      }
    }
    if (aside) {
      aside->run();
      std::lock_guard<std::mutex> lock(m_);
      --asideWorkers_;
      seen = generation_.load(std::memory_order_acquire); // batches set up meanwhile did not count it
      continue;
    }
    runTasks();
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(m_); // pairs with the predicate check in parallelFor's wait
      done_.notify_all();
    }
  }
}

void ThreadPool::parallelFor(int count, const std::function<void(int)>& task) {
  if (workers_.empty() || count <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(m_);
    task_ = &task;
    count_ = count;
    next_.store(0);
    pending_.store(int(workers_.size()) - asideWorkers_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  runTasks();
  auto finished = [&] { return pending_.load(std::memory_order_acquire) == 0; };
  if (!spinUntil(finished, spinMicros_)) {
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, finished);
  }
  task_ = nullptr;
}

} // namespace mw
