#include "opal/util/ParallelFor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

using namespace opal;

// Every index is visited once, in ranges that do not overlap, however the count divides into the
// chunks the threads take.
TEST(ParallelFor, VisitsEveryIndexOnceInRangesThatDoNotOverlap) {
    for (const std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(511), std::size_t(1543), std::size_t(100003)}) {
        std::vector<std::atomic<int>> visits(count);
        std::mutex mutex;
        std::set<std::size_t> starts;
        parallelFor(count, [&](std::size_t begin, std::size_t end) {
            ASSERT_LT(begin, end);
            ASSERT_LE(end, count);
            for (std::size_t i = begin; i < end; ++i) visits[i].fetch_add(1);
            std::lock_guard lock(mutex);
            EXPECT_TRUE(starts.insert(begin).second) << "a range started twice at " << begin;
        });
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(visits[i].load(), 1) << "index " << i << " of " << count;
    }
}

// A loop large enough for several threads runs on more than one where the machine has them: the
// first chunk waits (up to five seconds) for a chunk to start on another thread, which it can only
// if a second thread takes chunks while the first is busy.
TEST(ParallelFor, ALargeLoopRunsOnMoreThanOneThread) {
    if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one hardware thread";
    std::mutex mutex;
    std::condition_variable changed;
    std::set<std::thread::id> threads;
    bool first_taken = false;
    parallelFor(1 << 16, [&](std::size_t, std::size_t) {
        std::unique_lock lock(mutex);
        threads.insert(std::this_thread::get_id());
        changed.notify_all();
        if (first_taken) return;
        first_taken = true;
        changed.wait_for(lock, std::chrono::seconds(5), [&] { return threads.size() > 1; });
    });
    EXPECT_GT(threads.size(), 1u);
}

// A loop inside a loop's body (the pool is busy with the outer one, on the calling thread or on
// one of its own) runs all the same, with no deadlock, each inner index once.
TEST(ParallelFor, ALoopInsideALoopVisitsEveryIndexOnce) {
    constexpr std::size_t outer = 64, inner = 4096;
    std::vector<std::atomic<int>> visits(outer * inner);
    parallelFor(outer, [&](std::size_t begin, std::size_t end) {
        for (std::size_t o = begin; o < end; ++o)
            parallelFor(inner, [&](std::size_t b, std::size_t e) {
                for (std::size_t i = b; i < e; ++i) visits[o * inner + i].fetch_add(1);
            });
    }, 1);
    for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << "index " << i;
}

// Loops started from several threads at once (the window's worker builds a dentine while another
// loop runs) share the pool or run on threads of their own, and each visits its indices once.
TEST(ParallelFor, LoopsFromSeveralThreadsAtOnceEachVisitEveryIndexOnce) {
    constexpr std::size_t loops = 4, count = 50000, rounds = 20;
    std::vector<std::vector<std::atomic<int>>> visits(loops);
    for (auto& v : visits) v = std::vector<std::atomic<int>>(count);
    std::vector<std::thread> callers;
    for (std::size_t l = 0; l < loops; ++l)
        callers.emplace_back([&, l] {
            for (std::size_t r = 0; r < rounds; ++r)
                parallelFor(count, [&](std::size_t begin, std::size_t end) {
                    for (std::size_t i = begin; i < end; ++i) visits[l][i].fetch_add(1);
                });
        });
    for (auto& caller : callers) caller.join();
    for (std::size_t l = 0; l < loops; ++l)
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(visits[l][i].load(), int(rounds)) << "loop " << l << ", index " << i;
}

// Short loops one after another, as the untangling runs them: the pool's threads join some of
// them while they look out for the next and sleep between others, and a loop its caller finishes
// before they wake is not run twice nor waited for. Each visits its indices once, whichever
// thread took them, and none is left waiting.
TEST(ParallelFor, ManyShortLoopsInARowEachVisitEveryIndexOnce) {
    constexpr std::size_t count = 4096, loops = 3000;
    std::vector<std::atomic<int>> visits(count);
    for (std::size_t l = 0; l < loops; ++l) {
        parallelFor(count, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) visits[i].fetch_add(1, std::memory_order_relaxed);
        }, 1024);
        // Now and then a pause longer than the threads look out for: the next loop wakes them.
        if (l % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(visits[i].load(), int(loops)) << "index " << i;
}

// Each task runs once, however many there are against the threads.
TEST(ParallelTasks, RunsEachTaskOnce) {
    for (const std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(3), std::size_t(64)}) {
        std::vector<std::atomic<int>> runs(count);
        parallelTasks(count, [&](std::size_t task) {
            ASSERT_LT(task, count);
            runs[task].fetch_add(1);
        });
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << "task " << i << " of " << count;
    }
}

// Two tasks run on two threads where the machine has them (parallelFor's chunks would give both to
// one): the first waits (up to five seconds) for the second to start elsewhere.
TEST(ParallelTasks, TwoTasksRunSideBySide) {
    if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one hardware thread";
    std::mutex mutex;
    std::condition_variable changed;
    std::set<std::thread::id> threads;
    parallelTasks(2, [&](std::size_t task) {
        std::unique_lock lock(mutex);
        threads.insert(std::this_thread::get_id());
        changed.notify_all();
        if (task == 0) changed.wait_for(lock, std::chrono::seconds(5), [&] { return threads.size() > 1; });
    });
    EXPECT_EQ(threads.size(), 2u);
}
