// frontends/cli/progress.h: one self-overwriting status line on stderr for long work (loading a
// big model, --benchmark frames), shown only when stderr is a terminal (isatty(2)), so logs
// and pipes stay clean.
//
// Contract: show() replaces the line (at most ~10 updates a second unless `force`), clear()
// erases it; the destructor clears. Not thread-safe: use it from the thread doing the work.
#pragma once

#include <chrono>
#include <string>

namespace facet {

bool stderrIsTerminal();

class ProgressLine {
public:
    explicit ProgressLine(bool enabled = stderrIsTerminal()) : enabled_(enabled) {}
    ~ProgressLine() { clear(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    bool enabled() const { return enabled_; }
    void show(const std::string& text, bool force = false);
    void clear();

private:
    bool enabled_;
    bool visible_ = false;
    std::chrono::steady_clock::time_point lastShown_{};
};

} // namespace facet
