#include "frontends/viewer/turntable.h"

namespace facet {

float turntableAzimuth(const ViewSettings& settings, int frame, int frames) {
    const double base = double(settings.camera.azimuthDegrees.value_or(0.0f));
    return static_cast<float>(base + 360.0 * frame / frames);
}

ViewSettings turntableFrame(const ViewSettings& settings, int frame, int frames) {
    ViewSettings out = settings;
    out.camera.azimuthDegrees = turntableAzimuth(settings, frame, frames);
    return out;
}

} // namespace facet
