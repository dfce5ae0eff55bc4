// frontends/cli/render_command.h: `facet render MODEL... -o OUT.png`, an offscreen picture of a
// model, or of several models side by side (frontends/cli/tiling_options.h).
//
// Contract
// - addRenderCommand() registers the `render` subcommand on a CLI11 app; the option names
//   follow f3d (--resolution, --background-color, --camera-*, --up, ...). After the app parsed,
//   makeRenderRequest() checks what CLI11 cannot (cross-option rules) and returns the request,
//   throwing CLI::ValidationError otherwise. The request's ViewSettings
//   (frontends/viewer/view_settings.h) are the options that choose the picture; options not
//   given stay unset there, so the file's viewpoint, field of view and Background apply.
// - runRender() loads the model (frontends/viewer/load_model.h: STL, VRML 1.0, VRML97, gzip;
//   --no-inline reads no Inline / WWWInline files, for untrusted input), prints its warnings
//   (grouped, or every one with --verbose: frontends/viewer/warning_summary.h), checks
//   --viewpoint (and warns about a file viewpoint that does not show the model:
//   frontends/viewer/view_settings.h chooseViewpoint), and draws with frontends/viewer/frame.h
//   renderFrame(): the pixels depend on the ViewSettings and the size only. --turntable writes
//   its frames instead (frontends/cli/turntable_options.h). Warnings also say when a shape is lit
//   by more lights than GL has, and when headlight FALSE leaves lit shapes dark.
//   With several models (or --tile) it draws a sheet instead (frontends/cli/render_sheet.h),
//   with its own exit-code rule: a model that cannot be read gets a cell with its message, the
//   sheet is still written, and the exit code is 1.
// - Exit codes: 0 success (and --help), 1 bad input (unreadable or unknown model, the PNG
//   cannot be written; the message names the file), 2 bad command line (also a --viewpoint
//   the file does not have, found after loading).
// - The PNG goes through facet::writePng (temporary file + rename): a failed run leaves an
//   existing picture untouched. stdout gets "wrote OUT (WxH)"; --benchmark N prints
//   "frame ms: min A median B max C" on stderr.
// - --show-problems: the file's stored facets (formats/check/stored_facets.h) checked as `facet
//   check` does with its defaults, every offending facet and edge drawn over the picture with a
//   legend (frontends/viewer/problem_overlay.h), and "problems: ..." or "problems: no problems
//   found" on stdout (then the picture is the one without the option). One model, one frame:
//   with --turntable, several models, --stereo, --anti-aliasing or --cut (the overlay is not
//   cut) it is a bad command line (2).
// - Not thread-safe by itself; runRender() uses the Renderer's own worker threads.
#pragma once

#include "formats/model_file.h"
#include "frontends/cli/camera_options.h"
#include "frontends/cli/cli11_fwd.h"
#include "frontends/cli/cut_options.h"
#include "frontends/cli/display_options.h"
#include "frontends/cli/fog_options.h"
#include "frontends/cli/grid_options.h"
#include "frontends/cli/progress.h"
#include "frontends/cli/stereo_options.h"
#include "frontends/cli/texture_options.h"
#include "frontends/cli/tiling_options.h"
#include "frontends/cli/turntable_options.h"
#include "frontends/viewer/tiling.h"
#include "frontends/viewer/view_settings.h"

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace facet {

// What CLI11 writes into; the CLI::Option pointers tell which options were given.
struct RenderCommandLine {
    std::vector<std::string> models;
    std::string output;
    std::array<int, 2> resolution{1000, 600};
    std::array<float, 3> backgroundColor{0.2f, 0.2f, 0.2f};
    std::array<float, 3> cameraPosition{0, 0, 0};
    std::array<float, 3> cameraFocalPoint{0, 0, 0};
    std::array<float, 3> cameraViewUp{0, 1, 0};
    float cameraViewAngle = 30.0f;
    std::array<float, 2> cameraClippingRange{0, 0};
    std::string up = "+Y";
    std::string view = "front";
    std::string material = "default";
    std::array<float, 3> color{0.8f, 0.8f, 0.8f};
    std::string shading = "smooth";
    std::string lighting = "two-sided";
    std::string cull = "none";
    float creaseAngle = 60.0f;
    std::string stlColor = "auto";
    int threads = 0;
    int benchmark = 0;
    std::string viewpoint;
    bool noInline = false;
    bool verbose = false;
    DisplayCommandLine display; // --mode, --edges, --line-width, --point-size, --edge-color
    TextureCommandLine texture; // --texture* (frontends/cli/texture_options.h)
    StereoCommandLine stereo;   // --stereo*, --anti-aliasing (frontends/cli/stereo_options.h)
    CutCommandLine cut;         // --cut* (frontends/cli/cut_options.h)
    TilingCommandLine tiling;

    CLI::Option* backgroundColorOption = nullptr;
    CLI::Option* viewOption = nullptr;
    CLI::Option* viewpointOption = nullptr;
    CLI::Option* cameraPositionOption = nullptr;
    CLI::Option* cameraFocalPointOption = nullptr;
    CLI::Option* cameraViewUpOption = nullptr;
    CLI::Option* cameraViewAngleOption = nullptr;
    CLI::Option* cameraClippingRangeOption = nullptr;
    CLI::Option* materialOption = nullptr;
    CLI::Option* colorOption = nullptr;

    CameraCommandLine cameraTurn;   // --camera-azimuth-angle, -elevation-angle, -orthographic
    FogCommandLine fog;             // --fog*
    GridCommandLine grid;           // --grid, --grid-color, --walk
    TurntableCommandLine turntable; // --turntable, --turntable-delay
    bool showProblems = false;      // --show-problems
};

struct RenderRequest {
    std::vector<std::string> models; // one, or a sheet
    std::string output;              // empty only with benchmark > 0
    int width = 1000;
    int height = 600;
    ViewSettings view; // camera, material, shading, lighting, background
    StlOptions stl;
    bool allowInline = true;
    int threads = 0;
    int benchmark = 0;
    bool verbose = false;           // every warning, not grouped
    TurntableRequest turntable;     // frames > 0: --turntable's frames instead of one picture
    std::optional<TileChoice> tile; // set: a sheet of the models (tiling_options.h)
    bool showProblems = false;      // the check's problems over the picture
};

// The `render` subcommand; `line` must outlive the parse.
CLI::App* addRenderCommand(CLI::App& app, RenderCommandLine& line);

// Throws CLI::ValidationError for combinations CLI11 does not check.
RenderRequest makeRenderRequest(const RenderCommandLine& line);

// The options `render` and `view` share (every display option: --resolution, the camera,
// material, shading, lighting, modes, texture, stereo, fog, grid, cut, tiling, loading, threads,
// --verbose; not the model, -o, --benchmark or --turntable), registered on `command` and turned
// into r's models, size, ViewSettings and loading options (CLI::ValidationError naming the
// option, as makeRenderRequest). One function each, so the two commands cannot drift.
void addSharedViewOptions(CLI::App& command, RenderCommandLine& line);
void applySharedViewOptions(const RenderCommandLine& line, RenderRequest& r);

// Loads, renders, writes; returns the exit code (0, 1 or 2, see above) and prints messages to
// out / err.
int runRender(const RenderRequest& request, std::ostream& out, std::ostream& err);

// The steps runRender() and the sheet share. loadRenderModel(): the model read with the
// request's options; on failure the message is printed on err, returned in `error`, and the
// result is nullopt. printEmptySceneWarning() and printLightingNotes(): the warnings about what
// the scene will look like (no geometry; lights dropped, dark), each naming `model`.
std::optional<Scene> loadRenderModel(const std::string& model, const RenderRequest& request,
                                     ProgressLine& progress, std::ostream& err, std::string& error);
void printEmptySceneWarning(const Scene& scene, const std::string& model, std::ostream& err);
void printLightingNotes(const Scene& scene, const std::string& model, std::ostream& err);

} // namespace facet
