#include "core/optim/task_runner.h"

#include <catch2/catch.hpp>

#include <atomic>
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
