#include "formats/vrml/vrml.h"

#include "formats/io/file_io.h"
#include "formats/io/gzip.h"
#include "formats/load_error.h"
#include "formats/vrml/vrml_build.h"
#include "formats/vrml/vrml_url.h"

#include <filesystem>

namespace facet {

namespace {

std::string_view asText(std::span<const std::byte> data) {
    return {reinterpret_cast<const char*>(data.data()), data.size()};
}

vrml::ParseLimits limitsOf(const VrmlOptions& options) {
    vrml::ParseLimits limits;
    limits.maxDepth = options.maxNestingDepth;
    return limits;
}

// Parses `data` and adds its content to b.scene under `matrix`; returns the version.
vrml::Version readInto(vrml::Builder& b, std::span<const std::byte> data, const glm::mat4& matrix) {
    std::vector<std::byte> inflated;
    if (isGzip(data)) {
        inflated = gunzip(data, b.name, b.options.maxInflatedBytes);
        data = inflated;
    }
    std::string_view text = asText(data);
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3); // UTF-8 BOM
    vrml::Parsed parsed = vrml::parse(text, b.name, b.scene.warnings, limitsOf(b.options));
    if (parsed.version == vrml::Version::V1)
        vrml::buildVrml1(b, parsed.roots, matrix);
    else
        vrml::buildVrml2(b, parsed.roots, matrix);
    return parsed.version;
}

std::string directoryOf(const std::string& name) {
    std::filesystem::path p(name);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

} // namespace

namespace vrml {

std::string urlBaseDirectory(const Builder& b) {
    return b.inlineStack.size() > 1 || b.options.baseDirectory.empty() ? directoryOf(b.name)
                                                                       : b.options.baseDirectory;
}

void addInline(Builder& b, const std::vector<std::string>& urls, const glm::mat4& matrix,
               const Node& at) {
    if (!b.options.allowInline) {
        b.warn(at, at.type + " '" + urls[0] + "' not loaded (Inline is disabled)");
        return;
    }
    if (int(b.inlineStack.size()) > b.options.maxInlineDepth) {
        b.warn(at, at.type + " '" + urls[0] + "' not loaded: Inline nesting deeper than " +
                       std::to_string(b.options.maxInlineDepth));
        return;
    }
    const std::string base = urlBaseDirectory(b);
    std::string reasons;
    for (const std::string& url : urls) {
        LocalUrlPath local = localUrlPath(url, base);
        if (local.path.empty()) {
            reasons += " '" + url + "': " + local.reason + ";";
            continue;
        }
        FileBytes bytes;
        try {
            bytes = readUrlFile(local.path, b.options.maxInlineBytes);
        } catch (const LoadError& e) {
            reasons += " '" + local.path + "': " + e.message() + ";";
            continue;
        }
        std::string canonical = canonicalPath(local.path);
        for (const std::string& open : b.inlineStack)
            if (open == canonical) {
                b.warn(at, at.type + " '" + url + "' includes itself (cycle): not loaded again");
                return;
            }
        std::string outerName = b.name;
        b.name = local.path;
        b.inlineStack.push_back(canonical);
        try {
            readInto(b, bytes.bytes(), matrix);
        } catch (const LoadError& e) {
            // An unreadable inline file drops only its own content.
            b.name = outerName;
            b.inlineStack.pop_back();
            b.warn(at, at.type + " '" + url + "' not loaded: " + e.what());
            return;
        }
        b.name = outerName;
        b.inlineStack.pop_back();
        return;
    }
    if (!reasons.empty()) reasons.pop_back();
    b.warn(at, at.type + " not loaded:" + reasons);
}

} // namespace vrml

Scene readVrml(std::span<const std::byte> data, const std::string& name,
               const VrmlOptions& options) {
    Scene scene;
    vrml::Builder b{scene,           name, options, {}, options.maxShapes, false, {}, {}, 0,
                    glm::mat4(1.0f), {},   {}};
    b.inlineStack.push_back(vrml::canonicalPath(name));
    vrml::Version version = readInto(b, data, glm::mat4(1.0f));
    scene.format = version == vrml::Version::V1 ? "vrml1" : "vrml2";
    for (const Mesh& mesh : scene.meshes) checkMesh(mesh);
    return scene;
}

Scene readVrmlFile(const std::string& path, const VrmlOptions& options) {
    FileBytes file = readWholeFile(path);
    return readVrml(file.bytes(), path, options);
}

} // namespace facet
