// A fixed set of threads made once per run: run(job) calls job(0) .. job(size()-1) at
// once, job(0) on the calling thread, and returns when all have returned. The stepping
// of a run calls it once per sample block, so the hand-over is an atomic counter that
// the workers wait on (C++20 atomic wait: a short spin, then a futex), not a thread
// start per call.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace eulerlab {

class WorkerPool {
public:
    explicit WorkerPool(int size);
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;
    ~WorkerPool();

    int size() const { return static_cast<int>(workers_.size()) + 1; }
    // Runs job(b) for every b; an exception thrown by a job is rethrown here (the lowest
    // b's, so that which one surfaces does not depend on timing).
    void run(const std::function<void(int)>& job);

private:
    void work(int index);

    std::vector<std::thread> workers_;
    std::vector<std::exception_ptr> errors_;
    const std::function<void(int)>* job_ = nullptr;
    std::atomic<unsigned> generation_{0};
    std::atomic<int> pending_{0};
    std::atomic<bool> stop_{false};
};

// The machine's cores (std::thread::hardware_concurrency, at least 1).
int machine_threads();

}  // namespace eulerlab
