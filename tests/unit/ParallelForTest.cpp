#include "opal/util/ParallelFor.h"

#include <gtest/gtest.h>

#include <atomic>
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

// A loop large enough for several threads runs on more than one where the machine has them.
TEST(ParallelFor, ALargeLoopRunsOnMoreThanOneThread) {
    if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one hardware thread";
    std::mutex mutex;
    std::set<std::thread::id> threads;
    parallelFor(1 << 16, [&](std::size_t begin, std::size_t end) {
        volatile double sink = 0.0;
        for (std::size_t i = begin; i < end; ++i) sink = sink + double(i);
        std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
    });
    EXPECT_GT(threads.size(), 1u);
}
