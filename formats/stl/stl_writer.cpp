#include "formats/stl/stl_writer.h"

#include "formats/io/atomic_file.h"
#include "formats/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>
#include <stdexcept>

namespace facet {

namespace {

struct Facet {
    glm::vec3 normal;
    glm::vec3 corners[3];
    std::uint16_t attribute = 0; // VisCAM colour word, 0: none
};

constexpr glm::u8vec3 kNeutral(204, 204, 204); // what the reader gives facets without colour

// 8-bit colour -> VisCAM/SolidView word: bit 15, red 10-14, green 5-9, blue 0-4 (each the
// nearest 5-bit value, so formats/stl/stl.h's round(c * 255 / 31) gives back the same 5 bits).
std::uint16_t visCamWord(glm::u8vec3 c) {
    if (c == kNeutral) return 0;
    auto five = [](unsigned v) { return (v * 31u + 127u) / 255u; };
    return static_cast<std::uint16_t>(0x8000u | five(c.r) << 10 | five(c.g) << 5 | five(c.b));
}

// The shape's own colour word when it has no vertex colours: its material's diffuse, unless
// that is the default material's.
std::uint16_t materialWord(const Scene& scene, const Shape& shape) {
    if (!shape.material || *shape.material >= scene.materials.size()) return 0;
    glm::vec3 d(scene.materials[*shape.material].diffuse);
    if (d == glm::vec3(SceneMaterial{}.diffuse)) return 0;
    auto q = [](float f) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f));
    };
    return visCamWord({q(d.r), q(d.g), q(d.b)});
}

// Calls emit(facet) for every drawn triangle, in shape order, world coordinates.
template <class Emit>
void forEachFacet(const Scene& scene, bool colors, Emit&& emit) {
    for (const Shape& shape : scene.shapes) {
        if (shape.mesh >= scene.meshes.size() || !drawnWithoutViewer(scene, shape)) continue;
        const Mesh& mesh = scene.meshes[shape.mesh];
        const bool mirrored = glm::determinant(glm::mat3(shape.transform)) < 0;
        const bool vertexColors = colors && !mesh.colors.empty();
        const std::uint16_t shapeWord = colors && !vertexColors ? materialWord(scene, shape) : 0;
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            Facet f;
            glm::uvec3 sum(0);
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t i = mesh.indices[t + std::size_t(c)];
                glm::vec3 p = mesh.positions[i];
                f.corners[c] = glm::vec3(shape.transform * glm::vec4(p, 1.0f));
                if (vertexColors) sum += glm::uvec3(glm::u8vec3(mesh.colors[i]));
            }
            f.attribute = vertexColors ? visCamWord(glm::u8vec3((sum + 1u) / 3u)) : shapeWord;
            if (mirrored) std::swap(f.corners[1], f.corners[2]);
            glm::vec3 n = glm::cross(f.corners[1] - f.corners[0], f.corners[2] - f.corners[0]);
            float len = glm::length(n);
            f.normal = len > 0 && std::isfinite(len) ? n / len : glm::vec3(0);
            emit(f);
        }
    }
}

void appendFloat(std::vector<std::byte>& out, float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    for (int i = 0; i < 4; ++i) out.push_back(std::byte((bits >> (8 * i)) & 0xffu));
}

void appendText(std::vector<std::byte>& out, const char* text, std::size_t n) {
    const auto* b = reinterpret_cast<const std::byte*>(text);
    out.insert(out.end(), b, b + n);
}

void appendVec(std::vector<std::byte>& out, const char* keyword, glm::vec3 v) {
    char line[128];
    int n = std::snprintf(line, sizeof line, "%s %.9g %.9g %.9g\n", keyword, double(v.x),
                          double(v.y), double(v.z));
    appendText(out, line, std::size_t(n));
}

} // namespace

std::vector<std::byte> encodeStl(const Scene& scene, StlEncoding encoding,
                                 const std::string& solidName, bool facetColors) {
    std::vector<std::byte> out;
    if (encoding == StlEncoding::Binary) {
        std::size_t count = 0;
        forEachFacet(scene, false, [&](const Facet&) { ++count; });
        if (count > 0xffffffffu)
            throw std::runtime_error("binary STL holds at most 4294967295 facets");
        out.reserve(84 + count * 50);
        char header[81];
        std::snprintf(header, sizeof header, "%-80s", "facet binary STL");
        appendText(out, header, 80);
        for (int i = 0; i < 4; ++i) out.push_back(std::byte((count >> (8 * i)) & 0xffu));
        forEachFacet(scene, facetColors, [&](const Facet& f) {
            for (int k = 0; k < 3; ++k) appendFloat(out, f.normal[k]);
            for (const glm::vec3& c : f.corners)
                for (int k = 0; k < 3; ++k) appendFloat(out, c[k]);
            out.push_back(std::byte(f.attribute & 0xffu));
            out.push_back(std::byte(f.attribute >> 8));
        });
        return out;
    }
    std::string head = "solid " + solidName + "\n";
    appendText(out, head.data(), head.size());
    forEachFacet(scene, false, [&](const Facet& f) {
        appendVec(out, "  facet normal", f.normal);
        appendText(out, "    outer loop\n", 15);
        for (const glm::vec3& c : f.corners) appendVec(out, "      vertex", c);
        appendText(out, "    endloop\n  endfacet\n", 23);
    });
    std::string tail = "endsolid " + solidName + "\n";
    appendText(out, tail.data(), tail.size());
    return out;
}

void writeStlFile(const std::string& path, const Scene& scene, StlEncoding encoding,
                  bool facetColors) {
    std::vector<std::byte> bytes;
    try {
        bytes = encodeStl(scene, encoding, "facet", facetColors);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    writeFileAtomically(path, bytes);
}

} // namespace facet
