#include "frontends/window/frame_stats.h"

#include <algorithm>
#include <cstdio>

namespace facet {

void FrameStats::shown(double milliseconds) {
    if (frames > 0) {
        const double interval = milliseconds - lastMilliseconds;
        if (interval < kFrameStatsIdleMilliseconds) {
            ++intervals;
            sumMilliseconds += interval;
            worstMilliseconds = std::max(worstMilliseconds, interval);
        }
    }
    ++frames;
    lastMilliseconds = milliseconds;
}

std::string FrameStats::summary() const {
    char text[160];
    if (intervals == 0) {
        std::snprintf(text, sizeof text, "%zu frames shown", frames);
    } else {
        const double mean = sumMilliseconds / double(intervals);
        std::snprintf(text, sizeof text,
                      "%zu frames shown; while moving %zu intervals, mean %.1f ms (%.1f fps), "
                      "worst %.1f ms",
                      frames, intervals, mean, 1000.0 / mean, worstMilliseconds);
    }
    return text;
}

} // namespace facet
