#include "core/optim/task_runner.h"

#include "core/base/assert.h"

#include <algorithm>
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

ThreadPool::ThreadPool(int threads, int spinMicros)
    : spinMicros_(spinMicros), ranges_(size_t(std::max(1, threads))) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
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
void ThreadPool::runTasks(int self) {
  if (!homed_) {
    for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) (*task_)(i);
    return;
  }
  int at = 0;
  while (takeFront(ranges_[size_t(self)], at)) (*task_)(queue_[size_t(at)]);
  // Then the others' last tasks, from the thread with the most left.
  const int n = int(ranges_.size());
  while (true) {
    int victim = -1;
    uint32_t most = 0;
    for (int t = 0; t < n; ++t) {
      const uint64_t e = ranges_[size_t(t)].ends.load(std::memory_order_acquire);
      const uint32_t left = uint32_t(e) > uint32_t(e >> 32) ? uint32_t(e) - uint32_t(e >> 32) : 0;
      if (left > most) {
        most = left;
        victim = t;
      }
    }
    if (victim < 0) return;
    if (takeBack(ranges_[size_t(victim)], at)) (*task_)(queue_[size_t(at)]);
  }
}

bool ThreadPool::takeFront(Range& r, int& at) {
  uint64_t e = r.ends.load(std::memory_order_acquire);
  while (uint32_t(e >> 32) < uint32_t(e)) {
    if (r.ends.compare_exchange_weak(e, e + (uint64_t(1) << 32), std::memory_order_acq_rel)) {
      at = int(e >> 32);
      return true;
    }
  }
  return false;
}

bool ThreadPool::takeBack(Range& r, int& at) {
  uint64_t e = r.ends.load(std::memory_order_acquire);
  while (uint32_t(e >> 32) < uint32_t(e)) {
    if (r.ends.compare_exchange_weak(e, e - 1, std::memory_order_acq_rel)) {
      at = int(uint32_t(e)) - 1;
      return true;
    }
  }
  return false;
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
void ThreadPool::workerLoop(int self) {
  uint64_t seen = 0;
  auto woken = [&] {
    return stop_.load() || generation_.load(std::memory_order_acquire) != seen || asideQueued_.load();
  };
  while (true) {
    if (!spinUntil(woken, spinMicros_)) {
      workerSleeps_.fetch_add(1, std::memory_order_relaxed);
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
    runTasks(self);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(m_); // pairs with the predicate check in parallelFor's wait
      done_.notify_all();
    }
  }
}

void ThreadPool::parallelFor(int count, const std::function<void(int)>& task) {
  runBatch(count, task, nullptr);
}

void ThreadPool::parallelFor(int count, const std::function<void(int)>& task, const std::vector<int>& home) {
  runBatch(count, task, &home);
}

void ThreadPool::runBatch(int count, const std::function<void(int)>& task, const std::vector<int>* home) {
  if (workers_.empty() || count <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(m_);
    task_ = &task;
    count_ = count;
    next_.store(0);
    homed_ = home != nullptr;
    if (homed_) {
      MW_ASSERT(home->size() >= size_t(count), "parallelFor: a home for every task");
      const int n = int(ranges_.size());
      queue_.clear();
      for (int t = 0; t < n; ++t) {
        const uint64_t begin = queue_.size();
        for (int i = 0; i < count; ++i) {
          const int h = (*home)[size_t(i)];
          MW_ASSERT(h >= 0 && h < n, "parallelFor: home thread out of range");
          if (h == t) queue_.push_back(i);
        }
        ranges_[size_t(t)].ends.store(begin << 32 | uint64_t(queue_.size()), std::memory_order_relaxed);
      }
    }
    pending_.store(int(workers_.size()) - asideWorkers_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  runTasks(0);
  auto finished = [&] { return pending_.load(std::memory_order_acquire) == 0; };
  if (!spinUntil(finished, spinMicros_)) {
    callerSleeps_.fetch_add(1, std::memory_order_relaxed);
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, finished);
  }
  task_ = nullptr;
}

} // namespace mw
