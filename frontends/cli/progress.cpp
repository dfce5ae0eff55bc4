#include "frontends/cli/progress.h"

#include <cstdio>
#include <unistd.h>

namespace facet {

bool stderrIsTerminal() {
    return ::isatty(2) == 1;
}

void ProgressLine::show(const std::string& text, bool force) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (!force && visible_ && now - lastShown_ < std::chrono::milliseconds(100)) return;
    lastShown_ = now;
    // Carriage return, the text, then "erase to end of line" (ANSI EL).
    std::fprintf(stderr, "\r%s\033[K", text.c_str());
    std::fflush(stderr);
    visible_ = true;
}

void ProgressLine::clear() {
    if (!enabled_ || !visible_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    visible_ = false;
}

} // namespace facet
