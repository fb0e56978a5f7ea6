// TaskPool runs every task once, on workers that keep their index, and
// run_checked reports the failure of the lowest index on any thread count.
#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "libopt/solvers/task_pool.h"

using namespace libopt;

TEST_CASE("task pool: every index once per run, over many runs in quick succession") {
  for (int threads : {1, 2, 3}) {
    INFO(threads << " threads");
    TaskPool pool(threads);
    CHECK(pool.threads() == threads);
    std::vector<int> calls(97, 0);
    std::vector<std::thread::id> seen(static_cast<size_t>(threads));
    std::atomic<bool> same_thread{true};
    // Runs back to back (the workers poll between them) and after a pause
    // (they have gone to sleep on the condition variable).
    for (int run = 0; run < 300; ++run) {
      if (run == 150) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      pool.run(static_cast<int>(calls.size()), [&](int worker, int i) {
        ++calls[static_cast<size_t>(i)];  // each index by one task: no race
        // Worker w is always the same thread (per-worker scratch is safe);
        // only worker w touches seen[w].
        std::thread::id& first = seen[static_cast<size_t>(worker)];
        const std::thread::id me = std::this_thread::get_id();
        if (first == std::thread::id()) first = me;
        if (first != me) same_thread = false;
      });
    }
    for (int c : calls) CHECK(c == 300);
    CHECK(same_thread);
    CHECK(seen[0] == std::this_thread::get_id());  // worker 0 is the caller
  }
}

TEST_CASE("task pool: a throwing task's exception reaches the caller after all tasks ran") {
  TaskPool pool(2);
  std::atomic<int> ran{0};
  auto task = [&](int, int i) {
    ++ran;
    if (i == 7 || i == 30) throw std::runtime_error("task " + std::to_string(i));
  };
  try {
    pool.run(40, task);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "task 7");  // the lowest index's
  }
  CHECK(ran == 40);
  // The pool is usable afterwards.
  std::atomic<int> again{0};
  pool.run(10, [&](int, int) { ++again; });
  CHECK(again == 10);
}

TEST_CASE("run_checked: the lowest failing index's message, serial or on a pool") {
  auto task = [](int, int i, std::string* why) {
    if (i % 13 == 5) {
      *why = "index " + std::to_string(i);
      return false;
    }
    return true;
  };
  std::string serial;
  CHECK_FALSE(run_checked(nullptr, 60, task, &serial));
  CHECK(serial == "index 5");
  for (int threads : {1, 2, 4}) {
    TaskPool pool(threads);
    std::string message;
    CHECK_FALSE(run_checked(&pool, 60, task, &message));
    CHECK(message == serial);
    std::atomic<int> ran{0};
    std::string untouched = "unchanged";
    CHECK(run_checked(&pool, 60, [&](int, int, std::string*) { return ++ran > 0; }, &untouched));
    CHECK(ran == 60);
    CHECK(untouched == "unchanged");
  }
  // A serial run stops at the first failure.
  int calls = 0;
  CHECK_FALSE(run_checked(nullptr, 60, [&](int, int i, std::string*) { return ++calls, i < 3; }, nullptr));
  CHECK(calls == 4);
}

TEST_CASE("resolve_thread_count: 0 is the hardware's count, a positive count is kept") {
  CHECK(resolve_thread_count(3) == 3);
  CHECK(resolve_thread_count(0) >= 1);
}

TEST_CASE("for_this_thread: one kept pool per thread, never shared with a caller still holding it") {
  TaskPool* first = nullptr;
  {
    const std::shared_ptr<TaskPool> a = TaskPool::for_this_thread(2);
    CHECK(a->threads() == 2);
    first = a.get();
    // Held by `a`: a nested caller gets its own pool.
    const std::shared_ptr<TaskPool> nested = TaskPool::for_this_thread(2);
    CHECK(nested.get() != first);
    std::atomic<int> ran{0};
    nested->run(8, [&](int, int) { ++ran; });
    CHECK(ran == 8);
  }
  // Released: the next call on this thread gets the kept pool again.
  CHECK(TaskPool::for_this_thread(2).get() == first);
  // Another count replaces the idle kept pool; another thread keeps its own.
  const std::shared_ptr<TaskPool> three = TaskPool::for_this_thread(3);
  CHECK(three->threads() == 3);
  TaskPool* elsewhere = nullptr;
  std::thread([&] { elsewhere = TaskPool::for_this_thread(3).get(); }).join();
  CHECK(elsewhere != three.get());
  CHECK(TaskPool::for_this_thread(0)->threads() == 1);
}

TEST_CASE("run_split: each worker takes the same contiguous share at every run") {
  TaskPool pool(3);
  std::vector<int> owner(50, -1);
  pool.run_split(50, [&](int worker, int i) { owner[static_cast<size_t>(i)] = worker; });
  for (int w = 0; w < 3; ++w)  // shares [50 w / 3, 50 (w + 1) / 3): 16, 17 and 17 indices
    for (int i = 50 * w / 3; i < 50 * (w + 1) / 3; ++i) CHECK(owner[static_cast<size_t>(i)] == w);
  for (int run = 0; run < 20; ++run) {
    std::atomic<bool> same{true};
    pool.run_split(50, [&](int worker, int i) {
      if (owner[static_cast<size_t>(i)] != worker) same = false;
    });
    CHECK(same);
  }
  int calls = 0;
  pool.run_split(1, [&](int, int) { ++calls; });  // one task: the caller's alone
  CHECK(calls == 1);
}
