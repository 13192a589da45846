#pragma once
// Splits [0, count) into one contiguous range per hardware thread and runs `body(begin, end)`
// on each, the last range on the calling thread. For loops whose iterations are independent
// and cost about the same (queries against a built, read-only acceleration structure).

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace opal {

template <class Body>
void parallelFor(std::size_t count, Body&& body, std::size_t min_per_thread = 512) {
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = std::clamp<std::size_t>(count / std::max<std::size_t>(min_per_thread, 1), 1, hardware);
    if (threads == 1) {
        body(std::size_t(0), count);
        return;
    }
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    const std::size_t chunk = (count + threads - 1) / threads;
    for (std::size_t t = 0; t + 1 < threads; ++t)
        workers.emplace_back([&body, t, chunk, count] { body(t * chunk, std::min(count, (t + 1) * chunk)); });
    body((threads - 1) * chunk, count);
    for (auto& worker : workers) worker.join();
}

}  // namespace opal
