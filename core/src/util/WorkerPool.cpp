#include "opal/util/WorkerPool.h"

#include <algorithm>

namespace opal {

namespace {
// Set on the pool's threads, and on a caller while it runs its part of a loop: a loop inside
// a loop runs otherwise (the caller holds the pool, and trying its lock again would be undefined).
thread_local bool inside_the_pool = false;
}

WorkerPool& WorkerPool::shared() {
    static WorkerPool pool;
    return pool;
}

bool WorkerPool::help(std::size_t helpers, const std::function<void()>& work) {
    if (inside_the_pool) return false;
    std::unique_lock busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    if (threads_.empty()) {
        const std::size_t count = std::max(1u, std::thread::hardware_concurrency()) - 1;
        for (std::size_t i = 0; i < count; ++i) threads_.emplace_back([this, i] { serve(i); });
    }
    helpers = std::min(helpers, threads_.size());
    {
        std::lock_guard lock(state_);
        work_ = &work, helpers_ = helpers, running_ = helpers;
        ++generation_;
    }
    wake_.notify_all();
    inside_the_pool = true;
    work();
    inside_the_pool = false;
    std::unique_lock lock(state_);
    done_.wait(lock, [&] { return running_ == 0; });
    work_ = nullptr;
    return true;
}

void WorkerPool::serve(std::size_t index) {
    inside_the_pool = true;
    std::uint64_t seen = 0;
    std::unique_lock lock(state_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        if (index >= helpers_) continue;  // not asked for this loop
        const std::function<void()>& work = *work_;
        lock.unlock();
        work();
        lock.lock();
        if (--running_ == 0) done_.notify_all();
    }
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(state_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& thread : threads_) thread.join();
}

}  // namespace opal
