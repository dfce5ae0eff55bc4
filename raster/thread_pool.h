// raster/thread_pool.h: persistent worker threads for the pipeline's parallel stages.
//
// Contract
// - run(taskCount, fn) calls fn(task) once for every task in [0, taskCount), spread over the
//   workers and the calling thread, and returns when all have finished. Tasks are taken from a
//   shared counter, so which thread runs a task is not fixed: a task must write only data that
//   belongs to it (its tile, its range), which is what keeps images thread-count independent.
// - Not reentrant; call run() from one thread at a time. Between runs workers spin briefly, then
//   sleep.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace facet {

class ThreadPool {
public:
    explicit ThreadPool(int threads); // threads >= 1, counting the caller
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }
    void run(int taskCount, const std::function<void(int task)>& fn);

private:
    void workerLoop();
    void drain();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(int)>* job_ = nullptr;
    int taskCount_ = 0;
    std::atomic<int> nextTask_{0};
    int busyWorkers_ = 0;
    std::atomic<std::uint64_t> generation_{0}; // changed under mutex_, read by spinning workers
    bool stop_ = false;
    std::atomic<bool> stopFlag_{false};
};

} // namespace facet
