// frontends/window/frame_worker.h: `facet view`'s frames drawn on a render thread of their own,
// so that the event loop keeps taking input and building the menus while a frame is drawn.
//
// Contract
// - A FrameJob is everything one frame needs, owned by the job: a frameSnapshot() of the
//   session (frontends/window/view_session.h: the models' settings and cameras copied, their
//   Scenes and FrameResources shared) and the window size. The render thread runs
//   drawSession(job.session, renderer, width, height) with a Renderer of its own (`threads`
//   workers, counting the render thread), so the pixels are byte for byte a direct
//   drawSession()'s of the same state.
// - submit(): the job replaces one that is queued and not started yet (input folded: of
//   several jobs submitted during a frame only the latest is drawn); it never waits.
// - takeFinished(): the latest finished frame not taken yet (older ones are dropped), or
//   nullopt; never waits. waitIdle(): blocks until no job is queued or drawing.
// - busy(): a job is queued or drawing. serial: FrameJob::serial comes back in the FinishedFrame
//   (the loop numbers its jobs to know whether a frame shows the latest state).
// - onFinished (optional, set before the first submit): called on the render thread after each
//   frame (the frame is already there for takeFinished(); busy() until it returns), to wake
//   the event loop (e.g. SDL_PushEvent, which is thread-safe).
// - recycle(): gives a taken frame's framebuffers back, so that a steady drag does not
//   allocate them per frame.
// - Errors: what drawSession() throws is caught on the render thread and returned in
//   FinishedFrame::error (the frame's pictures are then unusable).
// - Thread-safety: every member function may be called from one thread (the loop's) while the
//   render thread draws; the render thread touches only the job it owns and each model's shared
//   FrameResources, which the caller must not modify while busy() (it may read their bounds).
//   The destructor waits for the frame being drawn and joins the thread.
#pragma once

#include "frontends/window/view_session.h"

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace facet {

struct FrameJob {
    ViewSession session; // a frameSnapshot()
    int width = 1;
    int height = 1;
    std::uint64_t serial = 0;
    bool coarse = false; // the snapshot draws coarse meshes
};

struct FinishedFrame {
    ViewSession session; // drawn: picture, status, layout, the models' lastCamera and picture
    std::uint64_t serial = 0;
    bool coarse = false;
    double milliseconds = 0.0; // drawing time on the render thread
    std::string error;         // non-empty: drawSession() threw this
};

class FrameWorker {
public:
    explicit FrameWorker(int threads, std::function<void()> onFinished = {});
    ~FrameWorker();
    FrameWorker(const FrameWorker&) = delete;
    FrameWorker& operator=(const FrameWorker&) = delete;

    void submit(FrameJob job);
    std::optional<FinishedFrame> takeFinished();
    void recycle(FinishedFrame frame);
    void waitIdle();
    bool busy() const;

private:
    void run();

    std::function<void()> onFinished_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<FrameJob> queued_;
    std::optional<FinishedFrame> finished_;
    std::optional<ViewSession> spare_; // framebuffers to draw the next frame into
    bool drawing_ = false;
    bool stop_ = false;
    int threads_;
    std::thread thread_;
};

} // namespace facet
