// frontends/viewer/frame_detail.h: which detail an interactive frame is drawn at: the exact
// scene, or its coarse mesh (frontends/viewer/coarse_mesh.h) while the user moves the camera.
//
// Contract
// - chooseDetail(): Coarse only when all of these hold: the camera is moving (a drag or wheel
//   event less than kMotionQuietMilliseconds ago), a coarse mesh is there for some model,
//   nothing needs the exact picture (a pending screenshot), and the last exact frame took
//   longer than kSmoothFrameMilliseconds to draw (0: unknown, treated as fast: the first frame
//   is always exact and measures it). Everything else is Exact.
// - motionStopped(): the camera has been still for kMotionQuietMilliseconds: the loop then
//   draws the exact frame in place of a coarse one, so it is shown that long plus one exact
//   frame after the motion stops (within issue 9's 100 ms once a frame takes 60 ms or less).
// - Pure functions of their arguments: thread-safe.
#pragma once

namespace facet {

inline constexpr double kSmoothFrameMilliseconds = 16.0; // 60 frames per second
inline constexpr double kMotionQuietMilliseconds = 40.0;

enum class FrameDetail { Exact, Coarse };

struct DetailInput {
    double sinceMotionMilliseconds = 1e9; // since the last drag / wheel event
    bool coarseAvailable = false;         // some model has a coarse mesh
    bool exactRequired = false;           // e.g. a screenshot is pending
    double lastExactMilliseconds = 0.0;   // drawing time of the last exact frame; 0: unknown
};

inline bool motionStopped(double sinceMotionMilliseconds) {
    return sinceMotionMilliseconds >= kMotionQuietMilliseconds;
}

inline FrameDetail chooseDetail(const DetailInput& in) {
    const bool moving = !motionStopped(in.sinceMotionMilliseconds);
    const bool slow = in.lastExactMilliseconds > kSmoothFrameMilliseconds;
    return moving && in.coarseAvailable && !in.exactRequired && slow ? FrameDetail::Coarse
                                                                     : FrameDetail::Exact;
}

} // namespace facet
