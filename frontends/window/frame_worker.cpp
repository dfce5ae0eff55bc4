#include "frontends/window/frame_worker.h"

#include <chrono>
#include <exception>
#include <utility>

namespace facet {

FrameWorker::FrameWorker(int threads, std::function<void()> onFinished)
    : onFinished_(std::move(onFinished)), threads_(threads), thread_([this] { run(); }) {}

FrameWorker::~FrameWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void FrameWorker::submit(FrameJob job) {
    {
        std::lock_guard lock(mutex_);
        queued_ = std::move(job); // a job not started yet is folded into this one
    }
    wake_.notify_all();
}

std::optional<FinishedFrame> FrameWorker::takeFinished() {
    std::lock_guard lock(mutex_);
    std::optional<FinishedFrame> frame = std::move(finished_);
    finished_.reset();
    return frame;
}

void FrameWorker::recycle(FinishedFrame frame) {
    std::lock_guard lock(mutex_);
    spare_ = std::move(frame.session);
}

void FrameWorker::waitIdle() {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return !queued_ && !drawing_; });
}

bool FrameWorker::busy() const {
    std::lock_guard lock(mutex_);
    return queued_.has_value() || drawing_;
}

void FrameWorker::run() {
    // The Renderer is made here: its workers belong to the render thread.
    Renderer renderer(threads_);
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || queued_.has_value(); });
        if (stop_) return;
        FrameJob job = std::move(*queued_);
        queued_.reset();
        drawing_ = true;
        if (spare_) {
            // Draw into the framebuffers of a frame the loop is done with (no allocation).
            std::swap(job.session.picture, spare_->picture);
            std::swap(job.session.status, spare_->status);
            spare_.reset();
        }
        lock.unlock();

        FinishedFrame frame;
        frame.serial = job.serial;
        frame.coarse = job.coarse;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            drawSession(job.session, renderer, job.width, job.height);
        } catch (const std::exception& e) {
            frame.error = e.what();
        }
        frame.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        frame.session = std::move(job.session);

        lock.lock();
        finished_ = std::move(frame); // an older one not taken is dropped
        lock.unlock();
        if (onFinished_) onFinished_();
        lock.lock();
        drawing_ = false; // after onFinished: waitIdle() returns once it has run
        wake_.notify_all();
    }
}

} // namespace facet
