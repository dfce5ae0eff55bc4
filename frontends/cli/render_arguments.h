// frontends/cli/render_arguments.h: the `facet render` command line that draws a given state,
// so that any view of `facet view` can be reproduced headless (its P key prints it).
//
// Contract
// - renderArguments(request, camera): the words after `facet` (first "render") whose parse
//   (frontends/cli/render_command.h makeRenderRequest) gives back the request's models, -o
//   output, --resolution W,H, ViewSettings and loading options, so `facet render` draws the
//   same pixels: every option that differs from the default `facet render` has, and only
//   options the parser accepts together (--pop only with --stereo anaglyph, --fog-density only
//   for exp and exp2, --cut-cap only with a --cut plane, ...; a setting that does not change
//   the picture in that state is left out). --threads and --verbose are not printed (the pixels
//   do not depend on them).
// - `camera` given (a camera the user moved, as drawn: frontends/viewer/view_controller.h
//   drawCamera): it replaces the settings' camera choices (--view, --viewpoint, --walk, the
//   azimuth and elevation) by --camera-position, --camera-focal-point, --camera-view-up and
//   --camera-view-angle, and, orthographic, --camera-orthographic --camera-parallel-scale h;
//   --camera-clipping-range only when the settings fix it (else both sides fit near/far to the
//   same box). Not given: the settings' own camera options.
// - Numbers: floatText(), the shortest decimal that CLI11's reading (strtold, then rounded to
//   float) turns back into the same float (else %.9g, which always does); so every float
//   round-trips exactly. A value that starts with '-' is written --option=VALUE (CLI11 would
//   take "-1,2,3" for an option otherwise); a model or -o path that starts with '-' gets "./"
//   in front (the same file).
// - Materials: a preset or "default" by name; --color R,G,B on top of the preset whose other
//   colours match. A state no option expresses (a material no preset and --color give) is named
//   in RenderArguments::notes, and the closest command is printed.
// - shellQuoted(): the word for a POSIX shell: as is when it is only letters, digits and
//   "_@%+=:,./-" (and not empty), else in single quotes with each ' written '\''.
//   shellCommand(): "facet" and the words, quoted, separated by spaces.
// - Pure functions: thread-safe.
#pragma once

#include "frontends/cli/render_command.h"
#include "frontends/viewer/camera.h"

#include <string>
#include <string_view>
#include <vector>

namespace facet {

struct RenderArguments {
    std::vector<std::string> words; // "render", MODEL..., "-o", OUT, ...
    std::vector<std::string> notes; // what the command cannot reproduce (see above)
};

RenderArguments renderArguments(const RenderRequest& request, const Camera* camera);

std::string floatText(float value);
std::string shellQuoted(std::string_view word);
std::string shellCommand(const std::vector<std::string>& words);

} // namespace facet
