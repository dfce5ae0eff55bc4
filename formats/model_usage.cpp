#include "formats/model_usage.h"

#include "formats/io/ascii_case.h"
#include "formats/io/gzip.h"
#include "formats/vrml/vrml_parser.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <initializer_list>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

namespace facet {

namespace {

using vrml::Node;
using vrml::NodePtr;
using vrml::Value;

struct UsageWalk {
    bool v1 = false;
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    std::unordered_set<const Node*> visited;
    std::unordered_set<const Node*> visitedTextured; // geometry walked for its texture coords
    std::unordered_set<const Node*> textures;
    bool haveNavigation = false, haveBackground = false, haveFog = false;

    void fields(const Node& n, std::initializer_list<const char*> names) {
        for (const char* name : names) {
            const Value* v = n.find(name);
            if (v && v->end > v->begin) ranges.emplace_back(v->begin, v->end);
        }
    }
    void nodes(const Node& n, const char* field) {
        if (const Value* v = n.find(field))
            for (const NodePtr& child : v->nodes) walk(child.get());
    }
    const Node* first(const Node& n, const char* field) {
        const Value* v = n.find(field);
        return v && !v->nodes.empty() ? v->nodes[0].get() : nullptr;
    }
    int integer(const Node& n, const char* field, int fallback) {
        const Value* v = n.find(field);
        return v && !v->numbers.empty() ? static_cast<int>(v->numbers[0]) : fallback;
    }

    void walk(const Node* n) {
        if (!n || !visited.insert(n).second) return;
        if (v1)
            walk1(*n);
        else
            walk2(*n);
    }

    void walk2(const Node& n) {
        const std::string& t = n.type;
        if (t == "Transform") {
            fields(n, {"translation", "rotation", "scale", "scaleOrientation", "center"});
            nodes(n, "children");
        } else if (t == "Group" || t == "Collision" || t == "Anchor") {
            nodes(n, "children");
        } else if (t == "Billboard") {
            fields(n, {"axisOfRotation"});
            nodes(n, "children");
        } else if (t == "Switch") {
            fields(n, {"whichChoice"});
            const Value* choice = n.find("choice");
            int which = integer(n, "whichChoice", -1);
            if (choice && which >= 0 && std::size_t(which) < choice->nodes.size())
                walk(choice->nodes[std::size_t(which)].get());
        } else if (t == "LOD") {
            fields(n, {"center", "range"});
            nodes(n, "level");
        } else if (t == "Inline") {
            fields(n, {"url"});
        } else if (t == "Shape") {
            const Node* g = first(n, "geometry");
            if (!g || g->type == "Text") return;
            walk(g);
            const Node* appearance = first(n, "appearance");
            walk(appearance);
            // Texture coordinates are read only for a textured shape.
            if (appearance && first(*appearance, "texture") && visitedTextured.insert(g).second) {
                if (g->type == "IndexedFaceSet") fields(*g, {"texCoordIndex"});
                if (g->type == "IndexedFaceSet" || g->type == "ElevationGrid")
                    nodes(*g, "texCoord");
            }
        } else if (t == "Appearance") {
            walk(first(n, "material"));
            if (const Node* tex = first(n, "texture")) {
                textures.insert(tex);
                walk(tex);
                walk(first(n, "textureTransform"));
            }
        } else if (t == "ImageTexture") {
            fields(n, {"url", "repeatS", "repeatT"});
        } else if (t == "PixelTexture") {
            fields(n, {"image", "repeatS", "repeatT"});
        } else if (t == "TextureTransform") {
            fields(n, {"center", "rotation", "scale", "translation"});
        } else if (t == "TextureCoordinate") {
            fields(n, {"point"});
        } else if (t == "Material") {
            fields(n, {"ambientIntensity", "diffuseColor", "emissiveColor", "shininess",
                       "specularColor", "transparency"});
        } else if (t == "IndexedFaceSet") {
            fields(n, {"coordIndex", "normalIndex", "colorIndex", "ccw", "solid", "convex",
                       "creaseAngle", "colorPerVertex", "normalPerVertex"});
            for (const char* f : {"coord", "normal", "color"}) nodes(n, f);
        } else if (t == "ElevationGrid") {
            fields(n, {"xDimension", "zDimension", "xSpacing", "zSpacing", "height", "ccw", "solid",
                       "creaseAngle", "colorPerVertex", "normalPerVertex"});
            for (const char* f : {"normal", "color"}) nodes(n, f);
        } else if (t == "Extrusion") {
            fields(n, {"spine", "crossSection", "scale", "orientation", "beginCap", "endCap", "ccw",
                       "solid", "convex", "creaseAngle"});
        } else if (t == "IndexedLineSet") {
            fields(n, {"coordIndex", "colorIndex", "colorPerVertex"});
            for (const char* f : {"coord", "color"}) nodes(n, f);
        } else if (t == "PointSet") {
            for (const char* f : {"coord", "color"}) nodes(n, f);
        } else if (t == "Coordinate") {
            fields(n, {"point"});
        } else if (t == "Normal") {
            fields(n, {"vector"});
        } else if (t == "Color") {
            fields(n, {"color"});
        } else if (t == "Box") {
            fields(n, {"size"});
        } else if (t == "Sphere") {
            fields(n, {"radius"});
        } else if (t == "Cone") {
            fields(n, {"bottomRadius", "height", "side", "bottom"});
        } else if (t == "Cylinder") {
            fields(n, {"radius", "height", "side", "top", "bottom"});
        } else if (t == "DirectionalLight" || t == "PointLight" || t == "SpotLight") {
            fields(n, {"on", "color", "intensity", "ambientIntensity", "direction", "location",
                       "attenuation", "radius", "beamWidth", "cutOffAngle"});
        } else if (t == "Viewpoint") {
            fields(n, {"position", "orientation", "fieldOfView", "description"});
        } else if (t == "NavigationInfo") {
            if (!std::exchange(haveNavigation, true)) fields(n, {"headlight"});
        } else if (t == "Background") {
            if (!std::exchange(haveBackground, true)) fields(n, {"skyColor"});
        } else if (t == "Fog") {
            if (!std::exchange(haveFog, true)) fields(n, {"color", "fogType", "visibilityRange"});
        }
    }

    void children1(const Node& n) {
        for (const NodePtr& c : n.children) walk(c.get());
    }

    void walk1(const Node& n) {
        const std::string& t = n.type;
        if (t == "Separator" || t == "WWWAnchor" || t == "TransformSeparator" || t == "Group") {
            children1(n);
        } else if (t == "Switch") {
            fields(n, {"whichChild"});
            int which = integer(n, "whichChild", -1);
            if (which == -3)
                children1(n);
            else if (which >= 0 && std::size_t(which) < n.children.size())
                walk(n.children[std::size_t(which)].get());
        } else if (t == "LOD") {
            fields(n, {"center", "range"});
            children1(n);
        } else if (t == "WWWInline") {
            fields(n, {"name"});
        } else if (t == "Coordinate3") {
            fields(n, {"point"});
        } else if (t == "Normal") {
            fields(n, {"vector"});
        } else if (t == "Material") {
            fields(n, {"ambientColor", "diffuseColor", "specularColor", "emissiveColor",
                       "shininess", "transparency"});
        } else if (t == "MaterialBinding" || t == "NormalBinding") {
            fields(n, {"value"});
        } else if (t == "ShapeHints") {
            fields(n, {"vertexOrdering", "shapeType", "creaseAngle"});
        } else if (t == "Transform") {
            fields(n, {"translation", "rotation", "scaleFactor", "scaleOrientation", "center"});
        } else if (t == "MatrixTransform") {
            fields(n, {"matrix"});
        } else if (t == "Translation") {
            fields(n, {"translation"});
        } else if (t == "Rotation") {
            fields(n, {"rotation"});
        } else if (t == "Scale") {
            fields(n, {"scaleFactor"});
        } else if (t == "IndexedFaceSet") {
            fields(n, {"coordIndex", "materialIndex", "normalIndex", "textureCoordIndex"});
        } else if (t == "Cube") {
            fields(n, {"width", "height", "depth"});
        } else if (t == "Sphere") {
            fields(n, {"radius"});
        } else if (t == "Cone") {
            fields(n, {"parts", "bottomRadius", "height"});
        } else if (t == "Cylinder") {
            fields(n, {"parts", "radius", "height"});
        } else if (t == "IndexedLineSet") {
            fields(n, {"coordIndex", "materialIndex"});
        } else if (t == "PointSet") {
            fields(n, {"startIndex", "numPoints"});
        } else if (t == "DirectionalLight" || t == "PointLight" || t == "SpotLight") {
            fields(n, {"on", "intensity", "color", "direction", "location", "cutOffAngle"});
        } else if (t == "PerspectiveCamera" || t == "OrthographicCamera") {
            fields(n, {"position", "orientation", "heightAngle"});
        } else if (t == "Texture2") {
            textures.insert(&n);
            fields(n, {"filename", "image", "wrapS", "wrapT"});
        } else if (t == "Texture2Transform") {
            fields(n, {"translation", "rotation", "scaleFactor", "center"});
        } else if (t == "TextureCoordinate2") {
            fields(n, {"point"});
        }
    }
};

std::uint64_t unionLength(std::vector<std::pair<std::size_t, std::size_t>>& ranges) {
    std::sort(ranges.begin(), ranges.end());
    std::uint64_t total = 0;
    std::size_t end = 0;
    for (auto [b, e] : ranges) {
        b = std::max(b, end);
        if (e > b) total += e - b, end = e;
    }
    return total;
}

void measureVrml(std::string_view text, const std::string& name, const ModelOptions& options,
                 ModelUsage& usage) {
    vrml::Header header;
    vrml::parseHeader(text, header);
    usage.header = std::string(header.text);
    std::vector<std::string> warnings;
    vrml::ParseLimits limits;
    limits.maxDepth = options.vrml.maxNestingDepth;
    limits.maxNumbersPerValue = 1; // the walk reads only whichChoice / whichChild
    vrml::Parsed parsed = vrml::parse(text, name, warnings, limits);
    UsageWalk walk;
    walk.v1 = parsed.version == vrml::Version::V1;
    walk.ranges.emplace_back(0, header.text.size());
    for (const NodePtr& root : parsed.roots) walk.walk(root.get());
    usage.neededBytes = unionLength(walk.ranges);
    usage.textures = walk.textures.size();
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::uint64_t asciiStlNumberBytes(std::string_view text) {
    std::uint64_t needed = 0;
    int numbersToCount = 0;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isSpace(text[i])) ++i;
        std::size_t start = i;
        while (i < text.size() && !isSpace(text[i])) ++i;
        if (i == start) break;
        std::string_view word = text.substr(start, i - start);
        if (numbersToCount > 0) {
            needed += word.size();
            --numbersToCount;
            continue;
        }
        if (word.size() != 6) continue; // numbers, mostly: no lower-case copy
        const std::string lower = asciiLowercase(word);
        if (lower == "vertex" || lower == "normal") numbersToCount = 3;
    }
    return needed;
}

} // namespace

ModelUsage measureModelUsage(std::span<const std::byte> data, const std::string& name,
                             const ModelOptions& options, const Scene& scene) {
    ModelUsage usage;
    usage.fileBytes = data.size();
    std::vector<std::byte> inflated;
    if (isGzip(data)) {
        usage.gzip = true;
        inflated = gunzip(data, name, options.vrml.maxInflatedBytes);
        data = inflated;
    }
    usage.measuredBytes = data.size();
    std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
    std::uint64_t bom = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    ModelFormat format = detectModelFormat(data);
    if (format == ModelFormat::Vrml1 || format == ModelFormat::Vrml2) {
        measureVrml(text.substr(bom), name, options, usage);
        return usage;
    }
    // STL: the reader's own decision, as the Scene reports it.
    if (scene.format == "stl-ascii") {
        usage.neededBytes = asciiStlNumberBytes(text);
        return usage;
    }
    bool colorsUsed = !scene.materials.empty();
    for (const Mesh& m : scene.meshes) colorsUsed = colorsUsed || !m.colors.empty();
    std::uint64_t facets = 0;
    if (data.size() >= 84) {
        std::uint32_t count = 0;
        for (int i = 0; i < 4; ++i)
            count |= std::uint32_t(std::to_integer<std::uint8_t>(data[80 + std::size_t(i)]))
                     << (8 * i);
        facets = std::min<std::uint64_t>(count, (data.size() - 84) / 50);
    }
    usage.neededBytes = std::min<std::uint64_t>(data.size(), 4 + facets * 48);
    if (colorsUsed) {
        usage.neededBytes += facets * 2;
        std::string_view head = text.substr(0, std::min<std::size_t>(80, text.size()));
        if (head.find("COLOR=") != head.npos || head.find("MATERIAL=") != head.npos)
            usage.neededBytes += 80;
        usage.neededBytes = std::min<std::uint64_t>(usage.neededBytes, data.size());
    }
    return usage;
}

} // namespace facet
