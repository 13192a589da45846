#pragma once
// The threads that parallelFor's loops share, started once. A thread costs tens of microseconds
// to start on a small machine, and the dentine's untangling alone runs a hundred short loops a
// build: started afresh for each, the threads cost more than the loops gained.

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

    // Runs `work` on up to `helpers` of the pool's threads and on the calling thread, and
    // returns once every one of them has returned from it. Returns false at once, having run
    // nothing, where the pool is busy with another loop (one on another thread) or where it is
    // asked from one of its own threads (a loop inside a loop): the caller then runs its loop
    // otherwise.
    bool help(std::size_t helpers, const std::function<void()>& work);

    ~WorkerPool();

private:
    WorkerPool() = default;
    void serve(std::size_t index);

    std::mutex busy_;   // held by the caller whose loop the pool runs
    std::mutex state_;  // guards what follows
    std::condition_variable wake_, done_;
    const std::function<void()>* work_ = nullptr;
    std::size_t helpers_ = 0, running_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace opal
