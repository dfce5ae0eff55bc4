// frontends/window/view_measure.h: the measure mode of `facet view`, without SDL: on and off,
// clicks that pick points on the model under the cursor, the distance printed, and the
// measurement drawn over the window (frontends/viewer/measure.h, measure_overlay.h).
//
// Contract
// - setMeasureMode() / toggleMeasureMode(): what kMeasureKey calls (and a menu item may call): on,
//   left clicks measure; off, every model's points are dropped. session.measuring is the mode.
// - measureClick(): a click at window pixel `window` (y down) in measure mode: the model under
//   it (view_session.h modelAt), its point from the last frame (frontends/viewer/measure.h
//   pickMeasurePoint: that frame's camera and depth buffer, the cut planes of its settings;
//   `snap` false: no snapping, Shift held). With no point (the background, the status line, a
//   caption) nothing changes: false. A first point (also the third click, which starts a new
//   measurement, and a second click on another model, which starts there) replaces every
//   model's points; the second on the same model completes the measurement and prints
//   measurementText() and a newline on `out`. True when the points changed.
// - MeasureClick: a left press, and its release with the cursor never more than
//   kClickSlopPixels (in x and in y) from the press, is a click at the press position; a drag
//   moves the camera as it always does and measures nothing.
// - drawMeasure(): after composeWindow() and before the menus: each model's points, line and
//   label (measure_overlay.h drawMeasureOverlay) in its cell of session.window (the picture's
//   rows above the status line) with the camera of its last frame, and, while the mode is on,
//   kMeasureHint at the picture's bottom left (at the status line's scale).
// - Not thread-safe (the session's).
#pragma once

#include "frontends/window/view_session.h"

#include <glm/glm.hpp>
#include <iosfwd>
#include <optional>
#include <string_view>

namespace facet {

inline constexpr int kClickSlopPixels = 3;
inline constexpr std::string_view kMeasureKey = "M"; // as SDL_GetKeyName spells it
inline constexpr const char* kMeasureHint = "measure: click two points (Esc: leave)";

void setMeasureMode(ViewSession& session, bool on);
void toggleMeasureMode(ViewSession& session);

bool measureClick(ViewSession& session, glm::ivec2 window, bool snap, std::ostream& out);

struct MeasureClick {
    std::optional<glm::ivec2> press; // window pixels of the left press, while it is a click
};
void measurePress(MeasureClick& click, glm::ivec2 window);
void measureMotion(MeasureClick& click, glm::ivec2 window);
// The click's position when this release ends one.
std::optional<glm::ivec2> measureRelease(MeasureClick& click, glm::ivec2 window);

void drawMeasure(ViewSession& session, Renderer& renderer);

} // namespace facet
