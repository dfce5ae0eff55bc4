#include "frontends/cli/check_command.h"

#include "formats/check/mesh_repair.h"
#include "formats/check/stored_facets.h"
#include "formats/stl/stl_writer.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/json_text.h"
#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <ostream>

namespace facet {

namespace {

// Floats as the shortest text that reads back as the same float: a place's coordinates can be
// searched for in an ASCII file, and JSON gives them exactly.
std::string shortest(float v) {
    return jsonNumber(v);
}

std::string point(glm::vec3 p) {
    return "(" + shortest(p.x) + " " + shortest(p.y) + " " + shortest(p.z) + ")";
}

std::string jsonPoint(glm::vec3 p) {
    return "[" + jsonNumber(p.x) + ", " + jsonNumber(p.y) + ", " + jsonNumber(p.z) + "]";
}

std::string readable(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

bool ruleChecked(const PartReport& part, Rule rule) {
    if (rule == Rule::NormalDirection) return part.hasFileNormals;
    if (rule == Rule::SelfIntersections) return part.selfIntersectionsChecked;
    return true;
}

std::string placeText(Rule rule, const ProblemPlace& p) {
    const std::string facet = "facet " + std::to_string(p.facet);
    const std::string edge = p.to ? "edge " + point(p.point) + " to " + point(*p.to) : "";
    switch (rule) {
    case Rule::NormalDirection:
        return facet + " at " + point(p.point) + ": stored normal " +
               (p.angleDegrees ? readable(*p.angleDegrees) + " degrees from the vertex order's"
                               : std::string("(0 0 0)"));
    case Rule::Orientation:
        return "facets " + std::to_string(p.facet) + " and " + std::to_string(p.otherFacet) +
               " run " + edge + " the same way";
    case Rule::VertexToVertex:
        return "vertex " + point(p.point) + " of facet " + std::to_string(p.otherFacet) +
               " on an edge of facet " + std::to_string(p.facet);
    case Rule::OpenEdges:
        return facet + ": " + edge;
    case Rule::NonManifoldEdges:
        return edge + " of " + std::to_string(p.facetsOnEdge) + " facets (" +
               std::to_string(p.facet) + ", " + std::to_string(p.otherFacet) + ", ...)";
    case Rule::DegenerateFacets:
        return facet + " at " + point(p.point);
    case Rule::DuplicateFacets:
        return facet + " repeats facet " + std::to_string(p.otherFacet) + ", at " + point(p.point);
    case Rule::PositiveOctant:
        return facet + ": vertex " + point(p.point);
    case Rule::InsideOut:
        return "the part of facet " + std::to_string(p.facet) + " at " + point(p.point);
    case Rule::SelfIntersections:
        return "facets " + std::to_string(p.facet) + " and " + std::to_string(p.otherFacet) +
               " cross, at " + point(p.point);
    }
    return facet;
}

std::string partText(const PartReport& part, bool strict) {
    std::string s;
    const std::string indent = part.label.empty() ? "  " : "    ";
    if (!part.label.empty()) s += "  " + part.label + ":\n";
    s += indent + std::to_string(part.facets) + " facets, " + std::to_string(part.vertices) +
         " vertices, " + std::to_string(part.edges) + " edges, " + std::to_string(part.components) +
         (part.components == 1 ? " part, " : " parts, ") + (part.closed ? "closed" : "not closed") +
         "\n";
    s += indent + (part.volume ? "volume " + readable(*part.volume) + ", " : "") + "area " +
         readable(part.area) + "\n";
    if (!part.bounds.empty)
        s += indent + "bounds " + point(part.bounds.min) + " to " + point(part.bounds.max) + "\n";
    for (std::size_t r = 0; r < kRuleCount; ++r) {
        const Rule rule = Rule(r);
        const ProblemCount& problem = part[rule];
        char name[24];
        std::snprintf(name, sizeof name, "%-20s", std::string(ruleName(rule)).c_str());
        s += indent + name;
        if (!ruleChecked(part, rule)) {
            s += rule == Rule::NormalDirection ? "not checked (the format stores no normals)\n"
                                               : "not checked (--self-intersections)\n";
            continue;
        }
        if (problem.count == 0) {
            s += "ok\n";
            continue;
        }
        s += ruleBroken(part, rule, strict) ? "BROKEN  " : "note    ";
        s += std::to_string(problem.count) + " " + std::string(ruleUnit(rule));
        if (rule == Rule::OpenEdges)
            s += ", " + std::to_string(part.holes) + (part.holes == 1 ? " hole" : " holes");
        if (rule == Rule::DegenerateFacets && part.repeatedVertexFacets > 0)
            s += ", " + std::to_string(part.repeatedVertexFacets) +
                 " of them with a repeated vertex";
        if (rule == Rule::NormalDirection && part.zeroNormals > 0)
            s += ", " + std::to_string(part.zeroNormals) + " of them (0 0 0)";
        if (rule == Rule::PositiveOctant && !strict) s += " (a broken rule with --strict)";
        s += "\n";
        for (const ProblemPlace& place : problem.places)
            s += indent + "    " + placeText(rule, place) + "\n";
        if (problem.count > problem.places.size())
            s += indent + "    ... " + std::to_string(problem.count - problem.places.size()) +
                 " more\n";
    }
    return s;
}

std::string placeJson(const ProblemPlace& p) {
    std::string s = "{\"facet\": " + std::to_string(p.facet);
    if (p.otherFacet) s += ", \"otherFacet\": " + std::to_string(p.otherFacet);
    s += ", \"point\": " + jsonPoint(p.point);
    if (p.to) s += ", \"to\": " + jsonPoint(*p.to);
    if (p.facetsOnEdge) s += ", \"facetsOnEdge\": " + std::to_string(p.facetsOnEdge);
    if (p.angleDegrees) s += ", \"angleDegrees\": " + jsonNumber(*p.angleDegrees);
    return s + "}";
}

std::string partJson(const PartReport& part, bool strict) {
    std::string s = "{\"label\": " + jsonString(part.label);
    s += ", \"facets\": " + std::to_string(part.facets);
    s += ", \"vertices\": " + std::to_string(part.vertices);
    s += ", \"edges\": " + std::to_string(part.edges);
    s += ", \"components\": " + std::to_string(part.components);
    s += ", \"closed\": " + std::string(part.closed ? "true" : "false");
    s += ", \"holes\": " + std::to_string(part.holes);
    s += ", \"volume\": " + (part.volume ? jsonNumber(*part.volume) : std::string("null"));
    s += ", \"area\": " + jsonNumber(part.area);
    s += ", \"bounds\": " + (part.bounds.empty
                                 ? std::string("null")
                                 : "{\"min\": " + jsonPoint(part.bounds.min) +
                                       ", \"max\": " + jsonPoint(part.bounds.max) + "}");
    s += ", \"zeroNormals\": " + std::to_string(part.zeroNormals);
    s += ", \"repeatedVertexFacets\": " + std::to_string(part.repeatedVertexFacets);
    s += ", \"rulesHold\": " + std::string(rulesHold(part, strict) ? "true" : "false");
    s += ", \"rules\": {";
    for (std::size_t r = 0; r < kRuleCount; ++r) {
        const Rule rule = Rule(r);
        const ProblemCount& problem = part[rule];
        s += (r ? ", " : "") + jsonString(std::string(ruleName(rule))) + ": {";
        s += "\"checked\": " + std::string(ruleChecked(part, rule) ? "true" : "false");
        s += ", \"broken\": " + std::string(ruleBroken(part, rule, strict) ? "true" : "false");
        s += ", \"count\": " + std::to_string(problem.count) + ", \"places\": [";
        for (std::size_t k = 0; k < problem.places.size(); ++k)
            s += (k ? ", " : "") + placeJson(problem.places[k]);
        s += "]}";
    }
    return s + "}}";
}

// The repairs of every part, written as one STL.
int runFix(const StoredFacets& stored, const CheckRequest& request, std::ostream& out,
           std::ostream& err) {
    Scene scene;
    PartRepair total;
    for (const FacetPart& part : stored.parts) {
        PartRepair repair = repairFacetPart(part, request.check.normalAngleDegrees);
        total.degenerateRemoved += repair.degenerateRemoved;
        total.duplicatesRemoved += repair.duplicatesRemoved;
        total.facetsTurned += repair.facetsTurned;
        total.partsTurnedOutward += repair.partsTurnedOutward;
        total.conflicts += repair.conflicts;
        total.normalsChanged += repair.normalsChanged;
        Mesh mesh;
        mesh.positions = std::move(repair.repaired.positions);
        mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
        mesh.indices = std::move(repair.repaired.indices);
        Shape shape;
        shape.mesh = std::uint32_t(scene.meshes.size());
        scene.meshes.push_back(std::move(mesh));
        scene.shapes.push_back(shape);
    }
    try {
        writeStlFile(request.fixOutput, scene,
                     stored.format == "stl-ascii" ? StlEncoding::Ascii : StlEncoding::Binary,
                     false);
    } catch (const std::exception& e) {
        err << errorNamingFile(request.fixOutput, e) << "\n";
        return 1;
    }
    const bool normalsStored = stored.format.starts_with("stl");
    out << "fixed: " << total.degenerateRemoved << " degenerate facet(s) removed, "
        << total.duplicatesRemoved << " duplicate facet(s) removed, " << total.facetsTurned
        << " facet(s) turned (" << total.partsTurnedOutward << " closed part(s) turned outward";
    if (total.conflicts > 0)
        out << "; " << total.conflicts << " edge(s) of non-orientable parts left inconsistent";
    out << "), ";
    if (normalsStored)
        out << "every normal recomputed from the vertex order (" << total.normalsChanged
            << " had been over " << readable(request.check.normalAngleDegrees) << " degrees off)";
    else
        out << "normals written from the vertex order";
    out << "; no vertex moved\n";
    out << "wrote " << request.fixOutput << " (" << scene.triangleCount() << " facets)\n";
    return 0;
}

} // namespace

CLI::App* addCheckCommand(CLI::App& app, CheckCommandLine& line) {
    CLI::App* cmd = app.add_subcommand(
        "check", "Check models against the STL rules (normals, edges, facets); --fix repairs");
    cmd->add_option("models", line.models, "Model files (STL, VRML 1.0, VRML97, gzip)")->required();
    cmd->add_flag("--json", line.json,
                  "One JSON object per file (an array for several files) instead of text");
    cmd->add_option("--normal-angle", line.normalAngle,
                    "A stored normal more than DEG degrees from the vertex order's breaks the rule")
        ->capture_default_str()
        ->check(finiteNumberIn(0.0f, 180.0f, false, false));
    cmd->add_option("--tolerance", line.tolerance,
                    "A vertex this close to an edge's interior (a fraction of the bounding-box "
                    "diagonal) breaks the vertex-to-vertex rule")
        ->capture_default_str()
        ->check(finiteNumberIn(0.0f, 1.0f, false, true));
    cmd->add_flag("--strict", line.strict,
                  "Coordinates outside the positive octant break the rules (default: reported)");
    cmd->add_flag("--self-intersections", line.selfIntersections,
                  "Also look for facets that cross each other (slower)");
    cmd->add_option("--fix", line.fixOutput,
                    "Write a repaired copy to this STL file (one model only): normals from the "
                    "vertex order, orientation made consistent (outward where closed), "
                    "degenerate and duplicate facets removed; no vertex moves");
    cmd->add_flag("--no-inline", line.noInline, "Do not read Inline / WWWInline files");
    addVerboseFlag(*cmd, line.verbose);
    return cmd;
}

CheckRequest makeCheckRequest(const CheckCommandLine& line) {
    if (!line.fixOutput.empty() && line.models.size() != 1)
        throw CLI::ValidationError("--fix", "repairs one model; " +
                                                std::to_string(line.models.size()) + " given");
    CheckRequest r;
    r.models = line.models;
    r.json = line.json;
    r.strict = line.strict;
    r.check.normalAngleDegrees = line.normalAngle;
    r.check.toleranceFraction = line.tolerance;
    r.check.selfIntersections = line.selfIntersections;
    r.fixOutput = line.fixOutput;
    r.allowInline = !line.noInline;
    r.verbose = line.verbose;
    return r;
}

bool fileRulesHold(const FileCheck& check, bool strict) {
    for (const PartReport& part : check.parts)
        if (!rulesHold(part, strict)) return false;
    return true;
}

std::string checkText(const FileCheck& check, bool strict) {
    std::string s = check.file + ": " + check.format + ", " + std::to_string(check.parts.size()) +
                    (check.parts.size() == 1 ? " part" : " parts") + "\n";
    std::size_t broken = 0;
    std::string names;
    for (const PartReport& part : check.parts) {
        s += partText(part, strict);
        for (std::size_t r = 0; r < kRuleCount; ++r)
            if (ruleBroken(part, Rule(r), strict)) {
                ++broken;
                const std::string name(ruleName(Rule(r)));
                if (names.find(name) == std::string::npos)
                    names += (names.empty() ? "" : ", ") + name;
            }
    }
    if (broken == 0)
        s += "  result: every rule holds\n";
    else
        s += "  result: " + std::to_string(broken) + " broken (" + names + ")\n";
    return s;
}

std::string checkJson(const FileCheck& check, bool strict) {
    std::string s =
        "{\"file\": " + jsonString(check.file) + ", \"format\": " + jsonString(check.format) +
        ", \"strict\": " + (strict ? "true" : "false") +
        ", \"rulesHold\": " + (fileRulesHold(check, strict) ? "true" : "false") + ", \"parts\": [";
    for (std::size_t k = 0; k < check.parts.size(); ++k)
        s += (k ? ", " : "") + partJson(check.parts[k], strict);
    s += "], \"warnings\": [";
    for (std::size_t k = 0; k < check.warnings.size(); ++k)
        s += (k ? ", " : "") + jsonString(check.warnings[k]);
    return s + "]}";
}

int runCheck(const CheckRequest& request, std::ostream& out, std::ostream& err) {
    VrmlOptions vrml;
    vrml.allowInline = request.allowInline;
    bool unreadable = false, broken = false;
    const bool array = request.json && request.models.size() > 1;
    if (array) out << "[\n";
    for (std::size_t k = 0; k < request.models.size(); ++k) {
        const std::string& path = request.models[k];
        std::string text;
        StoredFacets stored;
        bool read = false;
        try {
            stored = readStoredFacetsFile(path, vrml);
            read = true;
            FileCheck check{path, stored.format, {}, stored.warnings};
            for (const FacetPart& part : stored.parts)
                check.parts.push_back(checkFacetPart(part, request.check));
            printWarnings(check.warnings, request.verbose, err);
            broken |= !fileRulesHold(check, request.strict);
            text =
                request.json ? checkJson(check, request.strict) : checkText(check, request.strict);
        } catch (const std::exception& e) {
            std::string message = errorNamingFile(path, e);
            err << message << "\n";
            unreadable = true;
            if (!request.json) continue;
            text = "{\"file\": " + jsonString(path) + ", \"error\": " + jsonString(message) + "}";
        }
        if (array)
            out << "  " << text << (k + 1 < request.models.size() ? ",\n" : "\n");
        else if (request.json)
            out << text << "\n";
        else
            out << (k ? "\n" : "") << text;
        if (read && !request.fixOutput.empty() && runFix(stored, request, out, err) != 0)
            unreadable = true;
    }
    if (array) out << "]\n";
    return unreadable ? 1 : broken ? 3 : 0;
}

} // namespace facet
