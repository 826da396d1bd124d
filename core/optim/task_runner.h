// The optimizer does not own threads: it asks a TaskRunner to run independent tasks (one per
// chain) and waits for all of them (Jolt's injected JobSystem). Results do not depend on how the
// runner schedules them, so a design depends only on the device, the seed and the options.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace mw {

// A long task run beside the batches of parallelFor (the optimizer's plan move, which lasts as
// long as many blocks): a free thread takes it while the batches go on with the others. Its owner
// reads what it wrote only after wait(), at a point fixed by its own schedule, so results never
// depend on when, or on which thread, the task ran.
class AsideTask {
public:
  explicit AsideTask(std::function<void()> work) : work_(std::move(work)) {}
  // Returns once the task has run; runs it on the caller when no thread has taken it yet.
  void wait();
  // Drops the task if no thread has taken it yet, else waits for it (its result is not wanted).
  void drop();
  // Queued -> running for the caller; false when another thread took it first or it was dropped.
  bool claim();
  // Runs a claimed task and wakes its waiters.
  void run();

private:
  enum class State { Queued, Running, Done };
  std::function<void()> work_;
  std::mutex m_;
  std::condition_variable done_;
  State state_ = State::Queued;
};

class TaskRunner {
public:
  virtual ~TaskRunner() = default;
  // Runs task(0) ... task(count - 1), possibly concurrently, and returns when all are done.
  virtual void parallelFor(int count, const std::function<void(int)>& task) = 0;
  // The same, with a home thread for each task (home[i] in [0, threads()), 0 the caller): each
  // thread runs its own tasks first, in index order, then helps with the others' last ones. A task
  // that touches the same data at every batch (a chain's state and cost cache) then finds it in its
  // thread's cache. Which thread ran a task never changes the result.
  virtual void parallelFor(int count, const std::function<void(int)>& task, const std::vector<int>& home) {
    (void)home;
    parallelFor(count, task);
  }
  virtual int threads() const = 0;
  // Benchmarks (design --timings): how often a thread stopped polling and slept, so that the next
  // batch (a worker) or the end of the batch (the caller) had to wake it.
  struct Sleeps {
    uint64_t worker = 0; // a worker between batches
    uint64_t caller = 0; // the caller at the end of a batch
  };
  virtual Sleeps sleeps() const { return {}; }
  // Hands `work` to a thread that is not needed by the batches, if the runner has one; otherwise
  // it runs when its owner waits for it. One at a time: the previous one must have been waited
  // for or dropped.
  virtual std::shared_ptr<AsideTask> runAside(std::function<void()> work) {
    return std::make_shared<AsideTask>(std::move(work));
  }
};

// Runs everything on the calling thread (an aside task when it is waited for).
class InlineRunner final : public TaskRunner {
public:
  using TaskRunner::parallelFor; // the homed form runs in index order here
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
  void parallelFor(int count, const std::function<void(int)>& task, const std::vector<int>& home) override;
  int threads() const override { return int(workers_.size()) + 1; }
  Sleeps sleeps() const override {
    return {workerSleeps_.load(std::memory_order_relaxed), callerSleeps_.load(std::memory_order_relaxed)};
  }
  // A worker takes it when it is free (it then sits out the batches until the task is done).
  std::shared_ptr<AsideTask> runAside(std::function<void()> work) override;

private:
  void workerLoop(int self);
  void runTasks(int self);
  void runBatch(int count, const std::function<void(int)>& task, const std::vector<int>* home);

  // A thread's own tasks of a homed batch: queue_[begin, end) in order; the owner takes them from
  // the front, the others from the back, both ends packed in one word (front << 32 | back).
  struct alignas(64) Range {
    std::atomic<uint64_t> ends{0};
  };
  bool takeFront(Range& r, int& at);
  bool takeBack(Range& r, int& at);

  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};            // the next task index to hand out
  std::atomic<uint64_t> generation_{0}; // a new batch of tasks
  std::atomic<int> pending_{0};         // workers still busy with the batch
  std::atomic<bool> stop_{false};
  std::shared_ptr<AsideTask> aside_;     // queued, not taken yet (guarded by m_)
  std::atomic<bool> asideQueued_{false}; // aside_ is set: wakes a polling worker
  int asideWorkers_ = 0;                 // workers running an aside task (guarded by m_)
  int spinMicros_;
  std::atomic<uint64_t> workerSleeps_{0}, callerSleeps_{0}; // sleeps(): counters only
  bool homed_ = false;        // the batch has home threads: queue_ and ranges_ hold them
  std::vector<int> queue_;    // task indices grouped by home thread
  std::vector<Range> ranges_; // per thread: its group of queue_
};

} // namespace mw
