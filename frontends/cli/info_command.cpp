#include "frontends/cli/info_command.h"

#include "formats/io/file_io.h"
#include "frontends/cli/cli.h"
#include "frontends/viewer/warning_summary.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>
#include <tuple>

namespace facet {

namespace {

// JSON: "%.9g" (exact for floats); text: "%g" (readable).
std::string number(double v, const char* format = "%.9g") {
    if (!std::isfinite(v)) return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            } else {
                out += char(c);
            }
        }
    }
    return out + "\"";
}

std::string vec3(glm::vec3 v, const char* separator, const char* format = "%.9g") {
    return number(v.x, format) + separator + number(v.y, format) + separator + number(v.z, format);
}

// ISO/IEC 14772-1 4.14 table 4.5's names for a texture's components.
std::string componentsName(int components) {
    switch (components) {
    case 1:
        return "1 component (intensity)";
    case 2:
        return "2 components (intensity, alpha)";
    case 3:
        return "3 components (RGB)";
    default:
        return std::to_string(components) + " components (RGBA)";
    }
}

std::uint64_t distinctPositions(const Mesh& mesh) {
    std::vector<std::tuple<float, float, float>> p;
    p.reserve(mesh.positions.size());
    for (glm::vec3 v : mesh.positions) p.emplace_back(v.x, v.y, v.z);
    std::sort(p.begin(), p.end());
    return std::uint64_t(std::unique(p.begin(), p.end()) - p.begin());
}

} // namespace

CLI::App* addInfoCommand(CLI::App& app, InfoCommandLine& line) {
    CLI::App* cmd = app.add_subcommand(
        "info", "Describe model files: format, shapes, triangles, bounds, lights, warnings");
    cmd->add_option("models", line.models, "Model files (STL, VRML 1.0, VRML97, gzip)")->required();
    cmd->add_flag("--json", line.json,
                  "One JSON object per file (an array for several files) instead of text");
    cmd->add_flag("--no-inline", line.noInline, "Do not read Inline / WWWInline files");
    addVerboseFlag(*cmd, line.verbose);
    return cmd;
}

ModelInfo modelInfo(const std::string& path, const ModelOptions& options) {
    FileBytes file = readWholeFile(path);
    Scene scene = readModel(file.bytes(), path, options);
    ModelInfo info;
    info.file = path;
    info.format = scene.format;
    info.usage = measureModelUsage(file.bytes(), path, options, scene);
    info.shapes = scene.shapes.size();
    info.meshes = scene.meshes.size();
    info.triangles = scene.triangleCount();
    for (const Mesh& m : scene.meshes) {
        info.uniqueTriangles += m.triangleCount();
        info.vertices += m.positions.size();
        info.weldedVertices += distinctPositions(m);
    }
    for (const SceneLines& l : scene.lines) {
        if (l.points)
            info.points += l.positions.size();
        else
            info.lineSegments += l.indices.size() / 2;
    }
    info.bounds = sceneBounds(scene);
    info.materials = scene.materials.size();
    info.lights = scene.lights.size();
    for (const TextureImage& t : scene.textureImages)
        info.textureImages.push_back({t.source, t.width, t.height, t.components});
    for (const SceneViewpoint& v : scene.viewpoints) info.viewpoints.push_back(v.description);
    info.warnings = scene.warnings;
    return info;
}

std::string infoText(const ModelInfo& i, bool verbose) {
    std::string s = i.file + "\n";
    auto row = [&](const char* key, const std::string& value) {
        char label[16];
        std::snprintf(label, sizeof label, "%-12s", key);
        s += std::string("  ") + label + " " + value + "\n";
    };
    std::string format = i.format;
    if (!i.usage.header.empty()) format += " (" + i.usage.header + ")";
    if (i.usage.gzip) format += ", gzip-compressed";
    row("format:", format);
    row("shapes:", std::to_string(i.shapes) + " (" + std::to_string(i.meshes) + " meshes)");
    row("triangles:",
        std::to_string(i.triangles) + " drawn, " + std::to_string(i.uniqueTriangles) + " unique");
    row("lines:",
        std::to_string(i.lineSegments) + " segments, " + std::to_string(i.points) + " points");
    row("vertices:", std::to_string(i.weldedVertices) + " welded, " + std::to_string(i.vertices) +
                         " with normal/colour/texcoord splits");
    row("bounds:", i.bounds.empty ? std::string("empty")
                                  : "min " + vec3(i.bounds.min, " ", "%g") + ", max " +
                                        vec3(i.bounds.max, " ", "%g"));
    row("materials:", std::to_string(i.materials));
    row("textures:", i.usage.textures == 0 && i.textureImages.empty()
                         ? std::string("0")
                         : std::to_string(i.usage.textures) + " (" +
                               std::to_string(i.textureImages.size()) + " image(s) decoded)");
    for (const ModelInfo::TextureImageInfo& t : i.textureImages)
        s += "    " + std::to_string(t.width) + " x " + std::to_string(t.height) + ", " +
             componentsName(t.components) + ": " + t.source + "\n";
    row("lights:", std::to_string(i.lights));
    std::string vps = std::to_string(i.viewpoints.size());
    for (std::size_t k = 0; k < i.viewpoints.size(); ++k)
        vps += (k ? ", " : ": ") + std::to_string(k + 1) + " \"" + i.viewpoints[k] + "\"";
    row("viewpoints:", vps);
    char bytes[160];
    double percent = i.usage.measuredBytes
                         ? 100.0 * double(i.usage.unneededBytes()) / double(i.usage.measuredBytes)
                         : 0.0;
    std::snprintf(bytes, sizeof bytes, "%llu of %llu bytes%s (%.1f %%)",
                  static_cast<unsigned long long>(i.usage.unneededBytes()),
                  static_cast<unsigned long long>(i.usage.measuredBytes),
                  i.usage.gzip ? " inflated" : "", percent);
    row("not needed:", bytes);
    row("warnings:", std::to_string(i.warnings.size()));
    for (const std::string& w : summarizeWarnings(i.warnings, verbose)) s += "    " + w + "\n";
    return s;
}

std::string infoJson(const ModelInfo& i) {
    std::string s = "{";
    auto key = [&](const char* k) {
        if (s.size() > 1) s += ", ";
        s += jsonString(k) + ": ";
    };
    auto integer = [&](const char* k, std::uint64_t v) {
        key(k);
        s += std::to_string(v);
    };
    key("file");
    s += jsonString(i.file);
    key("format");
    s += jsonString(i.format);
    key("header");
    s += jsonString(i.usage.header);
    key("gzip");
    s += i.usage.gzip ? "true" : "false";
    integer("shapes", i.shapes);
    integer("meshes", i.meshes);
    integer("triangles", i.triangles);
    integer("uniqueTriangles", i.uniqueTriangles);
    integer("lineSegments", i.lineSegments);
    integer("points", i.points);
    integer("weldedVertices", i.weldedVertices);
    integer("vertices", i.vertices);
    key("bounds");
    s += i.bounds.empty ? std::string("null")
                        : "{\"min\": [" + vec3(i.bounds.min, ", ") + "], \"max\": [" +
                              vec3(i.bounds.max, ", ") + "]}";
    integer("materials", i.materials);
    integer("textures", i.usage.textures);
    key("textureImages");
    s += "[";
    for (std::size_t k = 0; k < i.textureImages.size(); ++k) {
        const ModelInfo::TextureImageInfo& t = i.textureImages[k];
        s += std::string(k ? ", " : "") + "{\"source\": " + jsonString(t.source) +
             ", \"width\": " + std::to_string(t.width) +
             ", \"height\": " + std::to_string(t.height) +
             ", \"components\": " + std::to_string(t.components) + "}";
    }
    s += "]";
    integer("lights", i.lights);
    key("viewpoints");
    s += "[";
    for (std::size_t k = 0; k < i.viewpoints.size(); ++k)
        s += (k ? ", " : "") + jsonString(i.viewpoints[k]);
    s += "]";
    integer("fileBytes", i.usage.fileBytes);
    integer("measuredBytes", i.usage.measuredBytes);
    integer("neededBytes", i.usage.neededBytes);
    integer("unneededBytes", i.usage.unneededBytes());
    integer("warningCount", i.warnings.size());
    key("warnings");
    s += "[";
    for (std::size_t k = 0; k < i.warnings.size(); ++k)
        s += (k ? ", " : "") + jsonString(i.warnings[k]);
    s += "]";
    key("warningSummary");
    s += "[";
    const std::vector<std::string> summary = summarizeWarnings(i.warnings, false);
    for (std::size_t k = 0; k < summary.size(); ++k) s += (k ? ", " : "") + jsonString(summary[k]);
    return s + "]}";
}

int runInfo(const InfoCommandLine& line, std::ostream& out, std::ostream& err) {
    ModelOptions options;
    options.vrml.allowInline = !line.noInline;
    int code = 0;
    bool array = line.json && line.models.size() > 1;
    if (array) out << "[\n";
    for (std::size_t k = 0; k < line.models.size(); ++k) {
        const std::string& path = line.models[k];
        std::string text;
        try {
            ModelInfo info = modelInfo(path, options);
            text = line.json ? infoJson(info) : infoText(info, line.verbose);
        } catch (const std::exception& e) {
            std::string message = errorNamingFile(path, e);
            err << message << "\n";
            code = 1;
            if (!line.json) continue;
            text = "{\"file\": " + jsonString(path) + ", \"error\": " + jsonString(message) + "}";
        }
        if (array)
            out << "  " << text << (k + 1 < line.models.size() ? ",\n" : "\n");
        else if (line.json)
            out << text << "\n";
        else
            out << (k ? "\n" : "") << text;
    }
    if (array) out << "]\n";
    return code;
}

} // namespace facet
