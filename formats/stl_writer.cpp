#include "formats/stl_writer.h"

#include "formats/atomic_file.h"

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
};

// Calls emit(facet) for every drawn triangle, in shape order, world coordinates.
template <class Emit>
void forEachFacet(const Scene& scene, Emit&& emit) {
    for (const Shape& shape : scene.shapes) {
        if (shape.mesh >= scene.meshes.size()) continue;
        const Mesh& mesh = scene.meshes[shape.mesh];
        const bool mirrored = glm::determinant(glm::mat3(shape.transform)) < 0;
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            Facet f;
            for (int c = 0; c < 3; ++c) {
                glm::vec3 p = mesh.positions[mesh.indices[t + std::size_t(c)]];
                f.corners[c] = glm::vec3(shape.transform * glm::vec4(p, 1.0f));
            }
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
                                 const std::string& solidName) {
    std::vector<std::byte> out;
    if (encoding == StlEncoding::Binary) {
        std::size_t count = 0;
        forEachFacet(scene, [&](const Facet&) { ++count; });
        if (count > 0xffffffffu)
            throw std::runtime_error("binary STL holds at most 4294967295 facets");
        out.reserve(84 + count * 50);
        char header[81];
        std::snprintf(header, sizeof header, "%-80s", "facet binary STL");
        appendText(out, header, 80);
        for (int i = 0; i < 4; ++i) out.push_back(std::byte((count >> (8 * i)) & 0xffu));
        forEachFacet(scene, [&](const Facet& f) {
            for (int k = 0; k < 3; ++k) appendFloat(out, f.normal[k]);
            for (const glm::vec3& c : f.corners)
                for (int k = 0; k < 3; ++k) appendFloat(out, c[k]);
            out.push_back(std::byte{0});
            out.push_back(std::byte{0});
        });
        return out;
    }
    std::string head = "solid " + solidName + "\n";
    appendText(out, head.data(), head.size());
    forEachFacet(scene, [&](const Facet& f) {
        appendVec(out, "  facet normal", f.normal);
        appendText(out, "    outer loop\n", 15);
        for (const glm::vec3& c : f.corners) appendVec(out, "      vertex", c);
        appendText(out, "    endloop\n  endfacet\n", 23);
    });
    std::string tail = "endsolid " + solidName + "\n";
    appendText(out, tail.data(), tail.size());
    return out;
}

void writeStlFile(const std::string& path, const Scene& scene, StlEncoding encoding) {
    std::vector<std::byte> bytes;
    try {
        bytes = encodeStl(scene, encoding);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    writeFileAtomically(path, bytes);
}

} // namespace facet
