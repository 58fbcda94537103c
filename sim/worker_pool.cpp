#include "sim/worker_pool.h"

namespace eulerlab {

WorkerPool::WorkerPool(int size) : errors_(static_cast<std::size_t>(size < 1 ? 1 : size)) {
    for (int b = 1; b < size; ++b) workers_.emplace_back([this, b] { work(b); });
}

WorkerPool::~WorkerPool() {
    stop_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(const std::function<void(int)>& job) {
    for (std::exception_ptr& e : errors_) e = nullptr;
    job_ = &job;
    pending_.store(size() - 1, std::memory_order_relaxed);
    // The release publishes job_ and pending_ to the workers, who acquire generation_.
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    try {
        job(0);
    } catch (...) {
        errors_[0] = std::current_exception();
    }
    for (int p = pending_.load(std::memory_order_acquire); p != 0; p = pending_.load(std::memory_order_acquire))
        pending_.wait(p, std::memory_order_acquire);
    for (std::exception_ptr& e : errors_)
        if (e) std::rethrow_exception(e);
}

void WorkerPool::work(int index) {
    unsigned seen = 0;
    for (;;) {
        generation_.wait(seen, std::memory_order_acquire);
        seen = generation_.load(std::memory_order_acquire);
        if (stop_.load(std::memory_order_relaxed)) return;
        try {
            (*job_)(index);
        } catch (...) {
            errors_[static_cast<std::size_t>(index)] = std::current_exception();
        }
        // The release hands this block's results (and error) to the caller of run().
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_all();
    }
}

int machine_threads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
}

}  // namespace eulerlab
