// frontends/cli/check_command.h: `facet check MODEL...`, the STL rules checked on model files
// (formats/check/), and `--fix OUT` to write a repaired copy.
//
// Contract
// - Per file, in the order given: each part (STL: the file; VRML: each shape,
//   formats/check/stored_facets.h) checked by formats/check/mesh_check.h with --normal-angle DEG
//   (default 45, in [0, 180]), --tolerance FRACTION (of the bounding-box diagonal, default
//   1e-6, in [0, 1)) and --self-intersections; each rule's count and first places, closed or
//   not, volume (closed and consistently oriented), area, bounding box. Text by default;
//   --json: one JSON object per file, an array of them for several files (as `facet info`;
//   keys in checkJson()). The reader's warnings go to stderr (grouped; every one with
//   --verbose) and into the JSON.
// - A rule is broken as formats/check/check_report.h ruleBroken() says: positive-octant only
//   with --strict, self-intersections only when checked.
// - --fix OUT (one model only): the repairs of formats/check/mesh_repair.h on every part,
//   written as one STL (ASCII when the input was ASCII STL, else binary) through
//   formats/stl/stl_writer.h (a temporary name, then a rename), and what changed listed on
//   stdout ("fixed: ..."); the report and the exit code are the input's.
// - Exit codes: 0 every rule holds in every file, 3 a rule is broken in some file, 1 a file
//   could not be read or OUT not written (wins over 3; the other files are still checked),
//   2 bad command line (every bad option value, --fix with several models).
// - Not thread-safe (CLI11 state); no shared state otherwise.
#pragma once

#include "formats/check/check_report.h"
#include "formats/check/mesh_check.h"
#include "frontends/cli/cli11_fwd.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace facet {

struct CheckCommandLine {
    std::vector<std::string> models;
    bool json = false;
    bool strict = false;
    bool selfIntersections = false;
    float normalAngle = 45.0f;
    float tolerance = 1e-6f;
    std::string fixOutput;
    bool noInline = false;
    bool verbose = false;
};

struct CheckRequest {
    std::vector<std::string> models;
    MeshCheckOptions check;
    bool json = false;
    bool strict = false;
    std::string fixOutput; // empty: no --fix
    bool allowInline = true;
    bool verbose = false;
};

CLI::App* addCheckCommand(CLI::App& app, CheckCommandLine& line);

// Throws CLI::ValidationError naming the option (--fix with several models).
CheckRequest makeCheckRequest(const CheckCommandLine& line);

// One file's result.
struct FileCheck {
    std::string file;
    std::string format; // Scene::format
    std::vector<PartReport> parts;
    std::vector<std::string> warnings;
};

bool fileRulesHold(const FileCheck& check, bool strict);
std::string checkText(const FileCheck& check, bool strict);
std::string checkJson(const FileCheck& check, bool strict);

int runCheck(const CheckRequest& request, std::ostream& out, std::ostream& err);

} // namespace facet
