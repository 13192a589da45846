#pragma once
// Runs `body(begin, end)` over [0, count) on every hardware thread (the calling one too), each
// taking the next chunk of the range as it finishes the last. For loops whose iterations are
// independent (queries against a built, read-only acceleration structure): their costs differ
// from one part of a tooth to another (a point deep in a fissure asks more than one on a flat
// side), and chunks handed out as threads come free keep all of them busy to the end. The threads
// are the shared WorkerPool's; where it is busy (a loop on another thread, or inside a loop),
// threads of the loop's own.

#include "opal/util/WorkerPool.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace opal {

template <class Body>
void parallelFor(std::size_t count, Body&& body, std::size_t min_per_thread = 512) {
    if (count == 0) return;
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = std::clamp<std::size_t>(count / std::max<std::size_t>(min_per_thread, 1), 1, hardware);
    if (threads == 1) {
        body(std::size_t(0), count);
        return;
    }
    // Sixteen chunks a thread: small enough to even out, large enough that taking one is free.
    const std::size_t chunk = std::max<std::size_t>(64, count / (16 * threads));
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (;;) {
            const std::size_t begin = next.fetch_add(chunk);
            if (begin >= count) return;
            body(begin, std::min(count, begin + chunk));
        }
    };
    if (WorkerPool::shared().help(threads - 1, work)) return;
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    for (std::size_t t = 0; t + 1 < threads; ++t) workers.emplace_back(work);
    work();
    for (auto& worker : workers) worker.join();
}

// Runs `task(i)` for each i in [0, count) on every hardware thread, each taking the next task as
// it finishes the last: for a few large tasks (a loop's shares, one a core), which parallelFor's
// chunks would hand to one thread.
template <class Task>
void parallelTasks(std::size_t count, Task&& task) {
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) task(i);
    };
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    if (count < 2 || hardware < 2 || !WorkerPool::shared().help(std::min(count, hardware) - 1, work)) work();
}

}  // namespace opal
