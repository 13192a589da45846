#include "opal/util/WorkerPool.h"

#include <algorithm>
#include <chrono>

namespace opal {

namespace {
// Set on the pool's threads, and on a caller while it runs its part of a loop: a loop inside
// a loop runs otherwise (the caller holds the pool, and trying its lock again would be undefined).
thread_local bool inside_the_pool = false;

// How long a thread that finished its part of a loop looks out for the next one before it sleeps.
// Waking a sleeping thread takes tens of microseconds on a small virtual machine, longer than many
// of the untangling's loops, which come one after another: a thread still awake joins the next at
// once. It yields while it waits, so that another thread with work gets the core. (200 µs was no
// faster for the crowns, and leaves the core later to the threads a build starts of its own.)
constexpr auto kLookOut = std::chrono::microseconds(50);

// Waits, yielding, until `done()` or kLookOut has passed.
template <class Done>
void lookOut(Done&& done) {
    const auto until = std::chrono::steady_clock::now() + kLookOut;
    while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
}
}  // namespace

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
        work_ = &work, helpers_ = helpers, open_ = true, joined_ = 0;
        published_.store(++generation_, std::memory_order_release);
    }
    wake_.notify_all();
    inside_the_pool = true;
    work();
    inside_the_pool = false;
    // The loop is closed: a thread that wakes only now has nothing left to take, and does not join
    // (the caller does not wait for it); those that joined are waited for.
    std::unique_lock lock(state_);
    open_ = false;
    if (joined_.load() > 0) {
        // Those that joined are finishing their last chunks: looked out for (kLookOut) before
        // sleeping, as the helpers look out for loops.
        lock.unlock();
        lookOut([&] { return joined_.load(std::memory_order_acquire) == 0; });
        lock.lock();
        done_.wait(lock, [&] { return joined_.load() == 0; });
    }
    work_ = nullptr;
    return true;
}

void WorkerPool::serve(std::size_t index) {
    inside_the_pool = true;
    std::uint64_t seen = 0;
    std::unique_lock lock(state_);
    for (;;) {
        if (!stop_ && generation_ == seen) {
            // Awake for a while first (kLookOut), then asleep until the next loop.
            lock.unlock();
            lookOut([&] { return published_.load(std::memory_order_acquire) != seen; });
            lock.lock();
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        }
        if (stop_) return;
        seen = generation_;
        if (index >= helpers_ || !open_) continue;  // not asked for this loop, or it is over
        ++joined_;
        const std::function<void()>& work = *work_;
        lock.unlock();
        work();
        lock.lock();
        if (joined_.fetch_sub(1, std::memory_order_acq_rel) == 1 && !open_) done_.notify_all();
    }
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(state_);
        stop_ = true;
        published_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    for (std::thread& thread : threads_) thread.join();
}

}  // namespace opal
