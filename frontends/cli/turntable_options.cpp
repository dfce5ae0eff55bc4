#include "frontends/cli/turntable_options.h"

#include "formats/io/ascii_case.h"
#include "formats/io/gif_writer.h"
#include "frontends/cli/option_checks.h"
#include "frontends/cli/progress.h"
#include "frontends/viewer/framebuffer_image.h"
#include "frontends/viewer/turntable.h"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string_view>
#include <vector>

namespace facet {

namespace {

bool endsWithGif(const std::string& path) {
    return path.size() >= 4 && asciiLowercase(path.substr(path.size() - 4)) == ".gif";
}

} // namespace

void addTurntableOptions(CLI::App& render, TurntableCommandLine& line) {
    line.framesOption =
        render
            .add_option("--turntable", line.frames,
                        "Write N frames, frame k with --camera-azimuth-angle A + 360 k / N (the "
                        "eye circles counter-clockwise seen from above); -o spin_%03d.png (one "
                        "integer conversion) or -o spin.gif (animated, 6x7x6 colour cube)")
            ->check(CLI::Range(1, 3600));
    line.delayOption =
        render
            .add_option("--turntable-delay", line.delayMilliseconds,
                        "GIF frame display time in ms (stored in hundredths of a second)")
            ->capture_default_str()
            ->check(CLI::Range(10, 655350));
}

bool isFramePattern(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        ++i;
        if (i < pattern.size() && pattern[i] == '%') continue;
        while (i < pattern.size() &&
               std::string_view("-+ 0#").find(pattern[i]) != std::string::npos)
            ++i;
        std::size_t widthDigits = 0;
        while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])))
            ++i, ++widthDigits;
        if (widthDigits > 3) return false; // a width of 1000 or more is no file name
        if (i >= pattern.size() || std::string_view("diu").find(pattern[i]) == std::string::npos)
            return false;
        ++conversions;
    }
    return conversions == 1;
}

std::string framePath(const std::string& pattern, int frame) {
    std::vector<char> buffer(pattern.size() + 1024);
    // The pattern passed isFramePattern(): one int conversion, width below 1000.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
    const int n = std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), frame);
#pragma GCC diagnostic pop
    return n < 0 ? pattern : std::string(buffer.data(), std::size_t(n));
}

TurntableRequest makeTurntableRequest(const TurntableCommandLine& line, const std::string& output,
                                      int benchmark) {
    TurntableRequest r;
    const bool turntable = optionGiven(line.framesOption);
    const bool delay = optionGiven(line.delayOption);
    if (!turntable) {
        if (delay) throw CLI::ValidationError("--turntable-delay", "needs --turntable");
        return r;
    }
    if (benchmark > 0)
        throw CLI::ValidationError("--turntable", "cannot be combined with --benchmark");
    if (output.empty()) throw CLI::ValidationError("--turntable", "needs -o PATTERN or -o OUT.gif");
    r.frames = line.frames;
    r.output = output;
    r.gif = endsWithGif(output);
    if (!r.gif && !isFramePattern(output))
        throw CLI::ValidationError("--output",
                                   "'" + output +
                                       "' must hold exactly one integer conversion for the frame "
                                       "number (e.g. spin_%03d.png; %% for a literal %), or end "
                                       "in .gif");
    if (delay && !r.gif) throw CLI::ValidationError("--turntable-delay", "applies to GIF output");
    r.delayCentiseconds = (line.delayMilliseconds + 5) / 10;
    return r;
}

int writeTurntable(const TurntableRequest& request, Renderer& renderer, const Scene& scene,
                   const ViewSettings& settings, int width, int height, FrameResources& resources,
                   Framebuffer& fb, std::ostream& out, std::ostream& err) {
    ProgressLine progress;
    std::string current = request.output;
    try {
        std::optional<AnimatedGifWriter> gif;
        if (request.gif) gif.emplace(request.output, width, height, request.delayCentiseconds);
        for (int k = 0; k < request.frames; ++k) {
            progress.show("frame " + std::to_string(k + 1) + "/" + std::to_string(request.frames));
            renderFrame(renderer, scene, turntableFrame(settings, k, request.frames), width, height,
                        resources, fb);
            if (gif) {
                gif->addFrame(framebufferImage(fb));
            } else {
                current = framePath(request.output, k);
                writePng(current, framebufferRows(fb));
            }
        }
        if (gif) gif->finish();
    } catch (const std::exception& e) {
        progress.clear();
        err << e.what() << "\n";
        return 1;
    }
    progress.clear();
    out << "wrote "
        << (request.gif ? request.output
                        : framePath(request.output, 0) + " .. " +
                              framePath(request.output, request.frames - 1))
        << " (" << request.frames << " frames, " << width << "x" << height << ")\n";
    return 0;
}

} // namespace facet
