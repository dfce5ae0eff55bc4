#include "raster/thread_pool.h"

#include <chrono>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace facet {

namespace {

// How long an idle worker spins for the next run before it sleeps on the condition variable. A
// frame issues a few runs back to back (vertices, binning, tiles); waking a sleeping thread costs
// tens of microseconds on a virtual machine, spinning costs only this much idle CPU.
constexpr auto kSpinTime = std::chrono::microseconds(200);

inline void cpuRelax() {
#if defined(__SSE2__)
    _mm_pause();
#endif
}

} // namespace

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        stopFlag_.store(true, std::memory_order_release);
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
        // Published last, with release: a spinning worker that sees it also sees the job.
        generation_.fetch_add(1, std::memory_order_release);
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
        const auto until = std::chrono::steady_clock::now() + kSpinTime;
        for (int i = 1; generation_.load(std::memory_order_acquire) == seen &&
                        !stopFlag_.load(std::memory_order_acquire);
             ++i) {
            cpuRelax();
            if ((i & 255) == 0 && std::chrono::steady_clock::now() > until) break;
        }
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(
                lock, [&] { return stop_ || generation_.load(std::memory_order_relaxed) != seen; });
            if (stop_) return;
            seen = generation_.load(std::memory_order_relaxed);
        }
        drain();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--busyWorkers_ == 0) done_.notify_one();
        }
    }
}

} // namespace facet
