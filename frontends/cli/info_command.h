// frontends/cli/info_command.h: `facet info MODEL...`, what a model file holds, as text or JSON.
//
// Contract
// - Per file, in the order given: its format, counts (shapes, meshes, triangles, lines,
//   vertices), bounds, materials, textures, lights, viewpoints, the bytes not needed for
//   display, and the reader's warnings (ModelInfo below says what each count counts).
// - Warnings: the text lists each distinct one once with its count and first place
//   (frontends/viewer/warning_summary.h), every one with --verbose. JSON always has them all
//   ("warnings", "warningCount": for programs, --verbose or not) and the grouped lines the
//   text prints without --verbose ("warningSummary").
// - Text: one block per file (format below, see runInfo). --json: one JSON object per file,
//   or an array of them for several files, with the same fields (keys in infoJson()).
// - Exit codes: 0 all read, 1 any file failed to read (its error on stderr; the others are
//   still printed, and in JSON the failed one is {"file": ..., "error": ...}), 2 bad command
//   line.
// - Not thread-safe by itself; no shared state.
#pragma once

#include "formats/model_file.h"
#include "formats/model_usage.h"
#include "frontends/cli/cli11_fwd.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace facet {

struct InfoCommandLine {
    std::vector<std::string> models;
    bool json = false;
    bool noInline = false;
    bool verbose = false;
};

// What `facet info` reports for one file: the detected format (Scene::format: stl-ascii,
// stl-binary, vrml1, vrml2) with the VRML header line and whether it was gzip-compressed; shapes
// (drawn instances) and meshes; triangles drawn (per shape instance) and unique (in memory, per
// mesh); line segments and points (IndexedLineSet / PointSet, per instance); vertices welded
// (distinct positions per mesh, summed over meshes) and display vertices (Mesh::positions,
// split where normals, colours or texture coordinates differ); the world bounding box of the
// shapes; materials, textures (texture nodes drawn, and each image decoded: size, components,
// source), lights, viewpoints (with their descriptions); the bytes not needed for display
// (formats/model_usage.h defines them exactly: "measured" is the file, or its inflated text for
// gzip); the reader's warnings, counted and listed.
struct ModelInfo {
    std::string file;
    std::string format; // Scene::format
    ModelUsage usage;
    std::size_t shapes = 0, meshes = 0;
    std::uint64_t triangles = 0, uniqueTriangles = 0;
    std::uint64_t lineSegments = 0, points = 0;
    std::uint64_t weldedVertices = 0, vertices = 0;
    Bounds bounds;
    std::size_t materials = 0, lights = 0;
    struct TextureImageInfo {
        std::string source;
        int width = 0, height = 0, components = 0;
    };
    std::vector<TextureImageInfo> textureImages; // Scene::textureImages
    std::vector<std::string> viewpoints;         // descriptions
    std::vector<std::string> warnings;
};

CLI::App* addInfoCommand(CLI::App& app, InfoCommandLine& line);

// Reads and measures one file; throws what the readers throw.
ModelInfo modelInfo(const std::string& path, const ModelOptions& options);

// verbose: every warning, else grouped.
std::string infoText(const ModelInfo& info, bool verbose = false);
std::string infoJson(const ModelInfo& info);

int runInfo(const InfoCommandLine& line, std::ostream& out, std::ostream& err);

} // namespace facet
