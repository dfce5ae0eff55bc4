#include "frontends/cli/version.h"

namespace facet {

namespace {

// The widest vector instructions this translation unit was compiled for: the same flags as
// raster/ (one FACET_ARCH for the whole build).
const char* vectorCode() {
#if defined(__AVX512F__)
    return "AVX-512";
#elif defined(__AVX2__)
    return "AVX2";
#elif defined(__SSE2__)
    return "SSE2";
#else
    return "none (scalar)";
#endif
}

} // namespace

std::string versionText() {
    std::string text = "facet " FACET_VERSION "\n";
    text += "built with " FACET_COMPILER ", -march=" FACET_BUILD_ARCH " (vector code: ";
    text += vectorCode();
    text += "), " FACET_BUILD_TYPE " build\n";
    text += FACET_BUILD_MESA ? "Mesa conformance tests and benchmarks: on\n"
                             : "Mesa conformance tests and benchmarks: off\n";
    text +=
        FACET_BUILD_WINDOW ? "window (facet view): built, SDL2" : "window (facet view): not built";
    return text;
}

} // namespace facet
