#include "frontends/cli/render_command.h"

#include "formats/load_error.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/option_checks.h"
#include "frontends/cli/progress.h"
#include "frontends/cli/render_sheet.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/framebuffer_image.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/problem_overlay.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <ostream>
#include <vector>

namespace facet {

namespace {

std::string joined(const std::vector<std::string>& names, const char* separator) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? separator : "") + names[i];
    return s;
}

CLI::Validator oneOf(std::vector<std::string> names) {
    std::string list = joined(names, ", ");
    return textCheck(
        [names](const std::string& v) {
            return std::find(names.begin(), names.end(), v) != names.end();
        },
        "one of: " + list);
}

glm::vec3 vec(const std::array<float, 3>& a) {
    return {a[0], a[1], a[2]};
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

CLI::App* addRenderCommand(CLI::App& app, RenderCommandLine& line) {
    CLI::App* cmd = app.add_subcommand("render", "Render a model to a PNG file, without a GPU");
    cmd->add_option("model", line.models,
                    "The model file: STL, VRML 1.0 or VRML97 (.wrl), gzip-compressed or not; "
                    "several: one picture with a cell for each (--tile)")
        ->required();
    cmd->add_option("-o,--output", line.output,
                    "The PNG file to write (required unless --benchmark)");
    addSharedViewOptions(*cmd, line);
    cmd->add_option("--benchmark", line.benchmark,
                    "Render the frame N times and print 'frame ms: min A median B max C' on "
                    "stderr")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000000));
    addTurntableOptions(*cmd, line.turntable);
    cmd->add_flag("--show-problems", line.showProblems,
                  "Draw what 'facet check' finds (open, non-manifold and inconsistent edges, "
                  "flipped, degenerate and duplicate facets, T-junctions) over the model, with a "
                  "legend");
    return cmd;
}

void addSharedViewOptions(CLI::App& app, RenderCommandLine& line) {
    CLI::App* cmd = &app;
    cmd->add_option("--resolution", line.resolution, "Image size W,H in pixels")
        ->delimiter(',')
        ->capture_default_str()
        ->check(CLI::Range(1, 16384));
    line.backgroundColorOption =
        cmd->add_option("--background-color", line.backgroundColor,
                        "Background colour R,G,B, each 0..1 (default: the file's Background "
                        "skyColor, else this)")
            ->delimiter(',')
            ->capture_default_str()
            ->check(finiteNumberIn(0, 1, false, false));

    const char* fitted = " (default: fitted to the model's bounding box)";
    line.cameraPositionOption =
        cmd->add_option("--camera-position", line.cameraPosition,
                        std::string("Camera position X,Y,Z in model coordinates") + fitted)
            ->delimiter(',')
            ->check(finiteNumber());
    line.cameraFocalPointOption =
        cmd->add_option("--camera-focal-point", line.cameraFocalPoint,
                        std::string("The point X,Y,Z the camera looks at") +
                            " (default: the bounding-box centre)")
            ->delimiter(',')
            ->check(finiteNumber());
    line.cameraViewUpOption =
        cmd->add_option("--camera-view-up", line.cameraViewUp,
                        "The direction X,Y,Z that points up on the screen (default: from --up "
                        "and --view)")
            ->delimiter(',')
            ->check(finiteNumber());
    line.cameraViewAngleOption =
        cmd->add_option("--camera-view-angle", line.cameraViewAngle,
                        "Vertical field of view in degrees, as gluPerspective")
            ->capture_default_str()
            ->check(finiteNumberIn(0, 180, true, true));
    line.cameraClippingRangeOption =
        cmd->add_option("--camera-clipping-range", line.cameraClippingRange,
                        "Near and far clipping distances NEAR,FAR, 0 < NEAR < FAR (default: "
                        "fitted to the model's bounding box)")
            ->delimiter(',')
            ->check(finiteNumberIn(0, 3.0e38f, true, false));

    cmd->add_option("--up", line.up,
                    "The model axis pointing up on the screen: +X, -X, +Y, -Y, +Z, -Z")
        ->capture_default_str()
        ->check(textCheck([](const std::string& s) { return parseUpAxis(s).has_value(); },
                          "one of +X, -X, +Y, -Y, +Z, -Z"));
    line.viewOption =
        cmd->add_option(
               "--view", line.view,
               "Camera direction: front, back, top, bottom, left, right, iso (see "
               "frontends/viewer/camera.h for the axes); given, it replaces the file's viewpoint")
            ->capture_default_str()
            ->check(textCheck([](const std::string& s) { return parseViewName(s).has_value(); },
                              "one of front, back, top, bottom, left, right, iso"));
    line.materialOption =
        cmd->add_option("--material", line.material,
                        "Material: " + joined(materialNames(), ", ") +
                            " ('default' is GL's grey; a material replaces the file's)")
            ->capture_default_str()
            ->check(oneOf(materialNames()));
    line.colorOption =
        cmd->add_option("--color", line.color,
                        "Ambient and diffuse colour R,G,B, each 0..1 (default: the material's)")
            ->delimiter(',')
            ->check(finiteNumberIn(0, 1, false, false));
    cmd->add_option("--shading", line.shading, "smooth (Gouraud) or flat (one colour per facet)")
        ->capture_default_str()
        ->check(oneOf({"smooth", "flat"}));
    cmd->add_option("--lighting", line.lighting,
                    "one-sided or two-sided (back faces lit with the reversed normal)")
        ->capture_default_str()
        ->check(oneOf({"one-sided", "two-sided"}));
    cmd->add_option("--cull", line.cull, "Face culling: none, back or front")
        ->capture_default_str()
        ->check(oneOf({"none", "back", "front"}));
    cmd->add_option("--crease-angle", line.creaseAngle,
                    "STL: edges whose facets differ by less than DEG degrees are smoothed "
                    "(0: flat facets)")
        ->capture_default_str()
        ->check(finiteNumberIn(0, 180, false, false));
    cmd->add_option("--stl-color", line.stlColor, "STL facet colours: auto, viscam, magics or off")
        ->capture_default_str()
        ->check(oneOf({"auto", "viscam", "magics", "off"}));
    line.viewpointOption =
        cmd->add_option("--viewpoint", line.viewpoint,
                        "The file's viewpoint to start from: N (1-based, in file order) or its "
                        "description (default: the first; see 'facet info')");
    cmd->add_flag("--no-inline", line.noInline,
                  "Do not read Inline / WWWInline files (for untrusted models)");
    cmd->add_option("--threads", line.threads, "Render threads (0: one per hardware thread)")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    addCameraOptions(*cmd, line.cameraTurn);
    addFogOptions(*cmd, line.fog);
    addGridOptions(*cmd, line.grid);
    addVerboseFlag(*cmd, line.verbose);
    addDisplayOptions(*cmd, line.display);
    addTextureOptions(*cmd, line.texture);
    addStereoOptions(*cmd, line.stereo);
    addCutOptions(*cmd, line.cut);
    addTilingOptions(*cmd, line.tiling);
}

RenderRequest makeRenderRequest(const RenderCommandLine& line) {
    RenderRequest r;
    r.output = line.output;
    if (r.output.empty() && line.benchmark == 0)
        throw CLI::ValidationError("--output", "an output file is required (-o OUT.png)");
    r.benchmark = line.benchmark;
    r.turntable = makeTurntableRequest(line.turntable, r.output, r.benchmark);
    applySharedViewOptions(line, r);
    if (r.tile && r.turntable.frames > 0)
        throw CLI::ValidationError("--turntable", "cannot be used with several models");
    r.showProblems = line.showProblems;
    if (r.showProblems) {
        const char* other = r.tile                                  ? "several models"
                            : r.turntable.frames > 0                ? "--turntable"
                            : r.view.stereo.mode != StereoMode::Off ? "--stereo"
                            : r.view.stereo.antiAliasing > 1        ? "--anti-aliasing"
                            : !r.view.cut.planes.empty()            ? "--cut"
                                                                    : nullptr;
        if (other)
            throw CLI::ValidationError("--show-problems",
                                       std::string("cannot be used with ") + other);
    }
    return r;
}

void applySharedViewOptions(const RenderCommandLine& line, RenderRequest& r) {
    r.models = line.models;
    r.width = line.resolution[0];
    r.height = line.resolution[1];

    ViewSettings& v = r.view;
    v.up = *parseUpAxis(line.up);
    if (optionGiven(line.viewOption)) v.standardView = *parseViewName(line.view);
    if (optionGiven(line.viewpointOption)) v.viewpoint = line.viewpoint;
    if (optionGiven(line.cameraPositionOption)) v.camera.position = vec(line.cameraPosition);
    if (optionGiven(line.cameraFocalPointOption)) v.camera.focalPoint = vec(line.cameraFocalPoint);
    if (optionGiven(line.cameraViewUpOption)) {
        glm::vec3 u = vec(line.cameraViewUp);
        if (glm::dot(u, u) == 0)
            throw CLI::ValidationError("--camera-view-up", "the view-up vector must not be zero");
        v.camera.viewUp = u;
    }
    if (v.camera.position && v.camera.focalPoint && *v.camera.position == *v.camera.focalPoint)
        throw CLI::ValidationError("--camera-position",
                                   "the camera position equals the focal point");
    // Unset, a file viewpoint keeps its own field of view; the fitted camera uses the default.
    if (optionGiven(line.cameraViewAngleOption)) v.camera.viewAngle = line.cameraViewAngle;
    if (optionGiven(line.cameraClippingRangeOption)) {
        float n = line.cameraClippingRange[0], f = line.cameraClippingRange[1];
        if (!(n > 0 && f > n))
            throw CLI::ValidationError("--camera-clipping-range", "needs 0 < NEAR < FAR, got " +
                                                                      std::to_string(n) + "," +
                                                                      std::to_string(f));
        v.camera.clippingRange = glm::vec2(n, f);
    }

    std::optional<Material> material = findMaterial(line.material);
    if (!material) // the validator has caught this already; keep the invariant visible
        throw CLI::ValidationError("--material", "unknown material '" + line.material + "'");
    v.material = *material;
    if (optionGiven(line.colorOption)) {
        glm::vec4 c(vec(line.color), 1.0f);
        v.material.ambient = c;
        v.material.diffuse = c;
    }
    v.overrideFileMaterials = optionGiven(line.materialOption) || optionGiven(line.colorOption);
    v.shading = line.shading == "flat" ? ShadeModel::Flat : ShadeModel::Smooth;
    v.twoSidedLighting = line.lighting == "two-sided";
    v.cull = line.cull == "back"    ? CullMode::Back
             : line.cull == "front" ? CullMode::Front
                                    : CullMode::None;
    if (optionGiven(line.backgroundColorOption)) v.background = vec(line.backgroundColor);
    applyDisplayOptions(line.display, v);
    applyTextureOptions(line.texture, v);
    applyStereoOptions(line.stereo, v);
    applyCameraOptions(line.cameraTurn, v);
    applyFogOptions(line.fog, v);
    applyGridOptions(line.grid, v);
    applyCutOptions(line.cut, v);
    if (v.stereo.mode != StereoMode::Off && v.camera.orthographic)
        throw CLI::ValidationError("--stereo", "cannot be used with --camera-orthographic (the "
                                               "eyes' frustums are perspective)");

    r.allowInline = !line.noInline;
    r.stl.creaseAngleDegrees = line.creaseAngle;
    r.stl.colorMode = line.stlColor == "viscam"   ? StlColorMode::VisCam
                      : line.stlColor == "magics" ? StlColorMode::Magics
                      : line.stlColor == "off"    ? StlColorMode::Off
                                                  : StlColorMode::Auto;
    r.threads = line.threads;
    r.verbose = line.verbose;
    applyTilingOptions(line.tiling, r);
    if (r.tile) { // a sheet draws each cell once, in place (frontends/viewer/frame.h)
        if (v.stereo.mode != StereoMode::Off)
            throw CLI::ValidationError("--stereo", "cannot be used with several models");
        if (v.stereo.antiAliasing > 1)
            throw CLI::ValidationError("--anti-aliasing", "cannot be used with several models");
    }
}

std::optional<Scene> loadRenderModel(const std::string& model, const RenderRequest& request,
                                     ProgressLine& progress, std::ostream& err,
                                     std::string& error) {
    try {
        ModelOptions options;
        options.stl = request.stl;
        options.vrml.allowInline = request.allowInline;
        Scene scene = loadModel(model, options);
        progress.clear();
        return scene;
    } catch (const LoadError& e) {
        error = e.what();
    } catch (const std::exception& e) {
        error = errorNamingFile(model, e);
    }
    progress.clear();
    err << error << "\n";
    return std::nullopt;
}

void printEmptySceneWarning(const Scene& scene, const std::string& model, std::ostream& err) {
    const bool drawsLines = std::any_of(scene.lines.begin(), scene.lines.end(),
                                        [](const SceneLines& l) { return !l.positions.empty(); });
    if (scene.triangleCount() == 0 && !drawsLines)
        err << model
            << ": warning: the model has no triangles, lines or points; the picture is empty\n";
}

void printLightingNotes(const Scene& scene, const std::string& model, std::ostream& err) {
    SceneLighting lighting = lightingSummary(scene);
    if (lighting.dropped > 0)
        err << model << ": warning: " << lighting.dropped << " lights dropped: GL has "
            << kMaxLights << " lights (for " << lighting.shapesDropping
            << " shape(s); kept: the headlight, then the file's lights in file order)\n";
    if (lighting.dark && scene.triangleCount() > 0)
        err << model
            << ": note: headlight FALSE and no lights: lit shapes show only their emissive "
               "colour (VRML97 4.14.4)\n";
}

int runRender(const RenderRequest& request, std::ostream& out, std::ostream& err) {
    if (request.tile) return runSheet(request, out, err);
    ProgressLine progress;
    const std::string& model = request.models.front();
    progress.show("loading " + model + " ...", true);
    std::string error;
    std::optional<Scene> loaded = loadRenderModel(model, request, progress, err, error);
    if (!loaded) return 1;
    const Scene& scene = *loaded;
    printWarnings(scene.warnings, request.verbose, err);
    printEmptySceneWarning(scene, model, err);

    const ViewSettings& view = request.view;
    if (view.viewpoint && !findViewpoint(scene, *view.viewpoint)) {
        err << model << ": error: --viewpoint " << *view.viewpoint
            << ": no such viewpoint; the file has " << scene.viewpoints.size();
        for (std::size_t i = 0; i < scene.viewpoints.size(); ++i)
            err << (i ? ", " : ": ") << i + 1 << " \"" << scene.viewpoints[i].description << "\"";
        err << "\n";
        return 2;
    }
    printLightingNotes(scene, model, err);

    FrameResources resources = prepareFrameResources(scene);
    if (std::optional<std::string> warning =
            chooseViewpoint(scene, resources.bounds, view,
                            float(request.width) / float(request.height))
                .warning)
        err << model << ": warning: " << *warning << "\n";
    if (!prepareTextureImage(scene, view, resources, err)) return 1;
    Renderer renderer(request.threads);
    Framebuffer fb;
    fb.resize(request.width, request.height);
    if (request.turntable.frames > 0)
        return writeTurntable(request.turntable, renderer, scene, view, request.width,
                              request.height, resources, fb, out, err);
    std::optional<ProblemOverlay> problems;
    if (request.showProblems) {
        try {
            VrmlOptions vrml;
            vrml.allowInline = request.allowInline;
            problems = buildProblemOverlay(readStoredFacetsFile(model, vrml));
        } catch (const LoadError& e) {
            err << e.what() << "\n";
            return 1;
        } catch (const std::exception& e) {
            err << errorNamingFile(model, e) << "\n";
            return 1;
        }
    }
    auto frame = [&] {
        renderFrame(renderer, scene, view, request.width, request.height, resources, fb);
        if (problems)
            drawProblemOverlay(renderer, fb,
                               frameCamera(scene, resources, view, request.width, request.height),
                               *problems);
    };
    try {
        if (request.benchmark > 0) {
            std::vector<double> ms;
            ms.reserve(static_cast<std::size_t>(request.benchmark));
            for (int i = 0; i < request.benchmark; ++i) {
                progress.show("frame " + std::to_string(i + 1) + "/" +
                              std::to_string(request.benchmark));
                auto t0 = std::chrono::steady_clock::now();
                frame();
                auto t1 = std::chrono::steady_clock::now();
                ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            }
            progress.clear();
            char line[160];
            std::snprintf(line, sizeof line, "frame ms: min %.3f median %.3f max %.3f",
                          *std::min_element(ms.begin(), ms.end()), median(ms),
                          *std::max_element(ms.begin(), ms.end()));
            err << line << "\n";
        } else {
            if (scene.triangleCount() > 1000000) progress.show("rendering ...", true);
            frame();
            progress.clear();
        }
    } catch (const std::exception& e) {
        progress.clear();
        err << model << ": error: rendering failed: " << e.what() << "\n";
        return 1;
    }

    if (problems) out << "problems: " << problemSummary(*problems) << "\n";
    if (request.output.empty()) return 0;
    try {
        writePng(request.output, framebufferRows(fb));
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return 1;
    }
    out << "wrote " << request.output << " (" << fb.width << "x" << fb.height << ")\n";
    return 0;
}

} // namespace facet
