// frontends/window/frame_stats.h: `facet view --frame-stats`: how smoothly frames came, for a
// user's bug report or a measurement of the window itself (under Xvfb, say).
//
// Contract
// - shown(t): a new frame was shown at t milliseconds (any steady clock). Two frames less than
//   kFrameStatsIdleMilliseconds apart belong to one burst of motion; a longer gap is idle time
//   (the window waited for input) and counts in no interval.
// - summary(): "N frames shown; while moving M intervals, mean A ms (F fps), worst W ms" with
//   A, F, W to one decimal; "N frames shown" alone when no two frames were close.
// - Plain data: one thread.
#pragma once

#include <cstddef>
#include <string>

namespace facet {

inline constexpr double kFrameStatsIdleMilliseconds = 250.0;

struct FrameStats {
    std::size_t frames = 0;
    std::size_t intervals = 0; // between frames of one burst
    double sumMilliseconds = 0.0;
    double worstMilliseconds = 0.0;
    double lastMilliseconds = 0.0;

    void shown(double milliseconds);
    std::string summary() const;
};

} // namespace facet
