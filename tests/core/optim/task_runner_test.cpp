#include "core/optim/task_runner.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace mw;

namespace {

// Many short batches, as the optimizer's blocks are: every task runs exactly once per batch, and
// parallelFor returns only after all of them.
void runBatches(TaskRunner& pool, int batches, int count) {
  std::vector<std::atomic<int>> runs(static_cast<size_t>(count));
  for (int b = 0; b < batches; ++b) {
    for (auto& r : runs) r.store(0);
    pool.parallelFor(count, [&](int i) { runs[size_t(i)].fetch_add(1); });
    int wrong = 0;
    for (auto& r : runs) wrong += r.load() != 1;
    REQUIRE(wrong == 0);
  }
}

} // namespace

TEST_CASE("the thread pool runs every task of every batch once", "[optim][threads]") {
  SECTION("polling between batches") {
    ThreadPool pool(3, 200);
    CHECK(pool.threads() == 3);
    runBatches(pool, 2000, 10);
  }
  SECTION("sleeping at once") {
    ThreadPool pool(2, 0);
    runBatches(pool, 500, 7);
  }
  SECTION("more threads than tasks, and one task") {
    ThreadPool pool(4, 50);
    runBatches(pool, 200, 2);
    runBatches(pool, 200, 1);
  }
}

TEST_CASE("a batch with home threads runs every task once, whoever is busy", "[optim][threads]") {
  SECTION("uneven homes and uneven tasks") {
    for (int threads : {2, 3}) {
      ThreadPool pool(threads, 100);
      std::vector<std::atomic<int>> runs(10);
      std::vector<int> home(10);
      for (int b = 0; b < 500; ++b) {
        // Uneven homes, all on one thread now and then, and uneven tasks: the others help.
        for (size_t i = 0; i < home.size(); ++i)
          home[i] = b % 7 == 0 ? threads - 1 : int((i * 7 + size_t(b)) % 3) % threads;
        for (auto& r : runs) r.store(0);
        pool.parallelFor(
            int(runs.size()),
            [&](int i) {
              if (i == b % 10 && b % 5 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
              runs[size_t(i)].fetch_add(1);
            },
            home);
        int wrong = 0;
        for (auto& r : runs) wrong += r.load() != 1;
        REQUIRE(wrong == 0);
        runBatches(pool, 1, 5); // undirected batches in between
      }
    }
  }
  SECTION("while the only worker runs an aside task, the caller runs its tasks too") {
    ThreadPool pool(2, 100);
    std::atomic<bool> started{false}, release{false};
    auto aside = pool.runAside([&] {
      started.store(true);
      while (!release.load()) std::this_thread::yield();
    });
    for (int i = 0; i < 2000 && !started.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(started.load());
    std::vector<int> home = {1, 1, 1, 0, 1};
    std::atomic<int> ran{0};
    pool.parallelFor(
        5, [&](int) { ran.fetch_add(1); }, home);
    CHECK(ran.load() == 5);
    release.store(true);
    aside->wait();
  }
  SECTION("the inline runner ignores homes") {
    InlineRunner inl;
    std::vector<int> order;
    inl.parallelFor(
        3, [&](int i) { order.push_back(i); }, std::vector<int>{0, 0, 0});
    CHECK(order == std::vector<int>{0, 1, 2});
  }
}

TEST_CASE("an aside task runs on a spare thread while the batches go on without it", "[optim][threads]") {
  ThreadPool pool(2, 200);
  std::atomic<bool> started{false}, release{false};
  std::atomic<int> ran{0};
  auto aside = pool.runAside([&] {
    started.store(true);
    while (!release.load()) std::this_thread::yield();
    ran.fetch_add(1);
  });
  // The worker takes it (the caller only waits here, so nobody else can).
  for (int i = 0; i < 2000 && !started.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(started.load());
  // The worker is held by the aside task: the batches complete on the caller alone.
  runBatches(pool, 200, 10);
  pool.parallelFor(3, [&](int i) {
    if (i == 2) release.store(true);
  });
  aside->wait();
  CHECK(ran.load() == 1);
  runBatches(pool, 200, 10); // the worker is back in the batches
}

TEST_CASE("aside tasks beside many batches each run once", "[optim][threads]") {
  ThreadPool pool(3, 50);
  std::atomic<int> ran{0};
  for (int round = 0; round < 100; ++round) {
    auto aside = pool.runAside([&] { ran.fetch_add(1); });
    runBatches(pool, 5, 10);
    if (round % 3 == 2) {
      aside->drop(); // run by then or not at all
    } else {
      aside->wait();
    }
  }
  CHECK(ran.load() >= 66);
  CHECK(ran.load() <= 100);
}

TEST_CASE("an aside task no thread took runs when waited for, or not at all when dropped",
          "[optim][threads]") {
  InlineRunner inl;
  ThreadPool single(1);
  for (TaskRunner* r : {static_cast<TaskRunner*>(&inl), static_cast<TaskRunner*>(&single)}) {
    int ran = 0;
    auto a = r->runAside([&] { ++ran; });
    CHECK(ran == 0);
    a->wait();
    CHECK(ran == 1);
    a->wait(); // once only
    CHECK(ran == 1);
    auto b = r->runAside([&] { ++ran; });
    b->drop();
    b->wait();
    CHECK(ran == 1);
  }
}

TEST_CASE("a pool waits for the aside task it runs before it goes", "[optim][threads]") {
  std::atomic<bool> started{false}, release{false};
  std::atomic<int> ran{0};
  std::shared_ptr<AsideTask> aside;
  std::thread releaser;
  {
    ThreadPool pool(2, 0);
    aside = pool.runAside([&] {
      started.store(true);
      while (!release.load()) std::this_thread::yield();
      ran.fetch_add(1);
    });
    for (int i = 0; i < 2000 && !started.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(started.load());
    releaser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      release.store(true);
    });
  } // joins the worker, which finishes the task first
  CHECK(ran.load() == 1);
  aside->wait();
  CHECK(ran.load() == 1);
  releaser.join();
}

TEST_CASE("homed and shared batches in turn on one pool run every task once", "[optim][threads]") {
  // ThreadSchedule::Adaptive switches between the two forms from one stage to the next.
  for (int threads : {2, 3}) {
    ThreadPool pool(threads, 50);
    std::vector<std::atomic<int>> runs(10);
    std::vector<int> home(10);
    for (int b = 0; b < 400; ++b) {
      for (size_t i = 0; i < home.size(); ++i) home[i] = int(i + size_t(b)) % threads;
      for (auto& r : runs) r.store(0);
      auto task = [&](int i) { runs[size_t(i)].fetch_add(1); };
      if ((b / 7) % 2 == 0)
        pool.parallelFor(int(runs.size()), task, home);
      else
        pool.parallelFor(int(runs.size()), task);
      int wrong = 0;
      for (auto& r : runs) wrong += r.load() != 1;
      REQUIRE(wrong == 0);
    }
  }
}

TEST_CASE("the pool counts the times its threads slept instead of polling", "[optim][threads]") {
  InlineRunner inl;
  CHECK(inl.sleeps().worker == 0);
  CHECK(inl.sleeps().caller == 0);
  ThreadPool sleepy(2, 0); // never polls: the worker sleeps before every batch
  for (int b = 0; b < 20; ++b) {
    std::this_thread::sleep_for(std::chrono::microseconds(200)); // the worker is asleep by now
    sleepy.parallelFor(4, [](int) {});
  }
  CHECK(sleepy.sleeps().worker >= 1);
}
