// frontends/cli/progress.h: one self-overwriting status line on stderr for long work (loading a
// big model, --benchmark frames), shown only when stderr is a terminal (isatty(2)), so logs
// and pipes stay clean.
//
// Contract
// - show() replaces the line with `text` (carriage return, text, erase to the end of the line);
//   at most ~10 updates a second unless `force`, so a tight loop costs nothing measurable.
// - clear() erases it; the destructor clears, so an early return or an exception leaves no
//   half line before the error message. Every message a command prints on stderr is printed
//   after clear().
// - Disabled (not a terminal, or enabled = false for tests), show() and clear() print nothing.
// - Not thread-safe: use it from the thread doing the work.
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
