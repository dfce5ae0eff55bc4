// frontends/cli/render_command.h: `facet render MODEL -o OUT.png`, an offscreen picture of a model.
//
// Contract
// - addRenderCommand() registers the `render` subcommand on a CLI11 app; the option names
//   follow f3d (--resolution, --background-color, --camera-*, --up, ...). After the app parsed,
//   makeRenderRequest() checks what CLI11 cannot (cross-option rules) and returns the request,
//   throwing CLI::ValidationError otherwise.
// - Models: any format formats/model_file.h reads (STL, VRML 1.0, VRML97, gzip), told by
//   content. A VRML file brings its materials, colours, lights and headlight
//   (frontends/viewer/scene_draw.h), its Background skyColor as the clear colour (unless
//   --background-color is given) and its first Viewpoint as the camera (frontends/viewer/camera.h
//   viewpointCamera) unless --view is given; --viewpoint N (1-based, file order) or NAME (the
//   description, or VRML 1.0 DEF name) picks another; the --camera-* options then override
//   parts of it; the fitted camera uses the viewer-independent bounds (formats/scene_view.h:
//   every LOD level, Billboards by the sphere they turn in), and Billboards and LODs are then
//   resolved for that camera. --no-inline reads no Inline / WWWInline files (untrusted input).
//   A warning says when a shape is lit by more lights than GL has. Lines and points
//   (IndexedLineSet, PointSet) are drawn unlit (scene_draw.h).
// - Exit codes: 0 success (and --help), 1 bad input (unreadable or unknown model, the PNG
//   cannot be written; the message names the file), 2 bad command line (also a --viewpoint
//   the file does not have, found after loading).
// - The PNG goes through facet::writePng (temporary file + rename): a failed run leaves an
//   existing picture untouched. stdout gets "wrote OUT (WxH)"; --benchmark N prints
//   "frame ms: min A median B max C" on stderr.
// - Not thread-safe by itself; runRender() uses the Renderer's own worker threads.
#pragma once

#include "formats/model_file.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/scene_draw.h"

#include <CLI/CLI.hpp>
#include <array>
#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace facet {

// What CLI11 writes into; the CLI::Option pointers tell which options were given.
struct RenderCommandLine {
    std::string model;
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
};

struct RenderRequest {
    std::string model;
    std::string output; // empty only with benchmark > 0
    int width = 1000;
    int height = 600;
    UpAxis up = UpAxis::PosY;
    ViewName view = ViewName::Front;
    CameraOverrides camera;
    DrawSettings draw;
    StlOptions stl;
    bool allowInline = true;
    bool backgroundGiven = false; // --background-color: wins over the file's Background
    bool viewGiven = false;       // --view: a fitted standard view, not the file's viewpoint
    bool viewAngleGiven = false;  // --camera-view-angle (camera.viewAngle is always set)
    std::optional<std::string> viewpoint; // --viewpoint N|NAME
    int threads = 0;
    int benchmark = 0;
};

// The `render` subcommand; `line` must outlive the parse.
CLI::App* addRenderCommand(CLI::App& app, RenderCommandLine& line);

// Throws CLI::ValidationError for combinations CLI11 does not check.
RenderRequest makeRenderRequest(const RenderCommandLine& line);

// Loads, renders, writes; returns the exit code (0 or 1) and prints messages to out / err.
int runRender(const RenderRequest& request, std::ostream& out, std::ostream& err);

// CLI11's message for a parse error on `err` (help text on `out`); returns 0 for --help,
// 2 for every real error.
int parseErrorExitCode(const CLI::App& app, const CLI::ParseError& error, std::ostream& out,
                       std::ostream& err);

// e.what() for the user: "PATH: error: WHAT" unless the message names `path` already (every
// LoadError does). For the subcommands' error lines.
std::string errorNamingFile(const std::string& path, const std::exception& e);

// The `facet` application's description, for the CLI::App the subcommands are added to.
inline constexpr const char* kFacetDescription =
    "facet: STL and VRML models on a CPU OpenGL 1.x pipeline";

// Parses `facet ARGS...` (args without the program name) into `app`, which holds the
// subcommands and needs exactly one of them, then calls makeRequests (the parsed options to
// requests; it may throw CLI::ParseError too). nullopt when both went well, else the exit code
// of parseErrorExitCode.
std::optional<int> parseFacetCommandLine(CLI::App& app, const std::vector<std::string>& args,
                                         std::ostream& out, std::ostream& err,
                                         const std::function<void()>& makeRequests);

// `facet ARGS...` restricted to the render subcommand (args without the program name):
// parse, validate, run. For tests, and what main() does for `render`.
int runRenderCommandLine(const std::vector<std::string>& args, std::ostream& out,
                         std::ostream& err);

// Loads a model of any format (told by content, formats/model_file.h). A file that is neither
// VRML nor gzip and does not read as STL, with an extension other than .stl, is reported as
// "unknown model format '.EXT'". Throws LoadError / std::runtime_error with the file named.
Scene loadModel(const std::string& path, const ModelOptions& options);
Scene loadModel(const std::string& path, const StlOptions& stl);

// The viewpoint `which` names: a 1-based number in file order, else a description (or VRML
// 1.0 DEF name) equal to it; nullopt when there is none.
std::optional<std::size_t> findViewpoint(const Scene& scene, const std::string& which);

// The camera runRender() uses: the chosen or first viewpoint (see above), else the fitted view,
// then the overrides. aspect = width / height.
Camera renderCamera(const Scene& scene, const RenderRequest& request,
                    std::optional<std::size_t> viewpoint, float aspect);

} // namespace facet
