#include "raster/thread_pool.h"

namespace facet {

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::drain() {
    for (;;) {
        int task = nextTask_.fetch_add(1, std::memory_order_relaxed);
        if (task >= taskCount_) return;
        (*job_)(task);
    }
}

void ThreadPool::run(int taskCount, const std::function<void(int)>& fn) {
    if (taskCount <= 0) return;
    if (workers_.empty() || taskCount == 1) {
        for (int i = 0; i < taskCount; ++i) fn(i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &fn;
        taskCount_ = taskCount;
        nextTask_.store(0, std::memory_order_relaxed);
        busyWorkers_ = static_cast<int>(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    drain();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busyWorkers_ == 0; });
    job_ = nullptr;
}

void ThreadPool::workerLoop() {
    std::uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        drain();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--busyWorkers_ == 0) done_.notify_one();
        }
    }
}

} // namespace facet
