// The optimizer does not own threads: it asks a TaskRunner to run independent tasks (one per
// chain) and waits for all of them (Jolt's injected JobSystem). Results do not depend on how the
// runner schedules them, so a design depends only on the device, the seed and the options.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mw {

class TaskRunner {
public:
  virtual ~TaskRunner() = default;
  // Runs task(0) ... task(count - 1), possibly concurrently, and returns when all are done.
  virtual void parallelFor(int count, const std::function<void(int)>& task) = 0;
  virtual int threads() const = 0;
};

// Runs everything on the calling thread.
class InlineRunner final : public TaskRunner {
public:
  void parallelFor(int count, const std::function<void(int)>& task) override {
    for (int i = 0; i < count; ++i) task(i);
  }
  int threads() const override { return 1; }
};

// A fixed pool of worker threads plus the calling thread. Tasks are handed out in index order
// to whichever thread is free (callers put the longest first), not dealt out in advance.
class ThreadPool final : public TaskRunner {
public:
  // spinMicros: how long an idle thread polls for the next batch (and the caller for the end of
  // one) before it sleeps; 0 sleeps at once.
  explicit ThreadPool(int threads, int spinMicros = 200);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void parallelFor(int count, const std::function<void(int)>& task) override;
  int threads() const override { return int(workers_.size()) + 1; }

private:
  void workerLoop();
  void runTasks();

  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};            // the next task index to hand out
  std::atomic<uint64_t> generation_{0}; // a new batch of tasks
  std::atomic<int> pending_{0};         // workers still busy with the batch
  std::atomic<bool> stop_{false};
  int spinMicros_;
};

} // namespace mw
