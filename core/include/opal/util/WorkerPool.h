#pragma once
// The threads that parallelFor's loops share, started once. A thread costs tens of microseconds
// to start on a small machine, and the dentine's untangling alone runs a hundred short loops a
// build: started afresh for each, the threads cost more than the loops gained.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace opal {

class WorkerPool {
public:
    // The pool of all threads but one (the caller's), started at the first loop.
    static WorkerPool& shared();

    // Runs `work` on the calling thread and on those of up to `helpers` of the pool's threads
    // that join before the caller's own run of it returns, and returns once each of them has
    // returned from it too. `work` must therefore be one that any thread may run, all of it or
    // none (parallelFor's: take the next chunk until none is left): a helper that wakes after
    // the caller finished it does not run it, and the caller does not wait for one to wake.
    // Returns false at once, having run nothing, where the pool is busy with another loop (one on
    // another thread) or where it is asked from one of its own threads (a loop inside a loop): the
    // caller then runs its loop otherwise.
    bool help(std::size_t helpers, const std::function<void()>& work);

    ~WorkerPool();

private:
    WorkerPool() = default;
    void serve(std::size_t index);

    std::mutex busy_;   // held by the caller whose loop the pool runs
    std::mutex state_;  // guards what follows
    std::condition_variable wake_, done_;
    const std::function<void()>* work_ = nullptr;
    std::size_t helpers_ = 0;                // asked for the loop
    std::atomic<std::size_t> joined_{0};     // running it now (changed under state_)
    bool open_ = false;                     // the caller is still running its part
    std::uint64_t generation_ = 0;          // one more for each loop
    std::atomic<std::uint64_t> published_{0};  // generation_, for threads looking out without the lock
    bool stop_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace opal
