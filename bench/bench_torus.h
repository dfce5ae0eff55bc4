// bench/bench_torus.h: the generated test mesh of the STL benchmarks (bench_stl, bench_check):
// a closed torus of 1000 x 500 quads, two triangles each (1,000,000 facets), as a triangle
// soup the way STL stores it and as the bytes of a binary STL file, built once per process.
// Its seam wraps exactly (indices modulo the segment counts), so the mesh is closed and every
// edge has two facets; normals point outward, by the right-hand rule of the vertex order.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <glm/glm.hpp>
#include <numbers>
#include <vector>

namespace facet::bench {

constexpr int kRing = 1000; // segments around the main ring
constexpr int kTube = 500;  // segments around the tube

struct Torus {
    std::vector<glm::vec3> corners; // 3 per triangle, a triangle soup as STL stores it
    std::vector<glm::vec3> normals; // 1 per triangle
};

inline const Torus& torus() {
    static const Torus t = [] {
        Torus r;
        auto at = [](int i, int j) {
            double u = 2 * std::numbers::pi * (i % kRing) / kRing;
            double v = 2 * std::numbers::pi * (j % kTube) / kTube;
            double R = 10, a = 3;
            return glm::vec3(float((R + a * std::cos(v)) * std::cos(u)),
                             float((R + a * std::cos(v)) * std::sin(u)), float(a * std::sin(v)));
        };
        r.corners.reserve(size_t(kRing) * kTube * 6);
        for (int i = 0; i < kRing; ++i)
            for (int j = 0; j < kTube; ++j) {
                glm::vec3 p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1),
                          p01 = at(i, j + 1);
                for (glm::vec3 q : {p00, p10, p11, p00, p11, p01}) r.corners.push_back(q);
            }
        for (size_t c = 0; c < r.corners.size(); c += 3)
            r.normals.push_back(glm::normalize(
                glm::cross(r.corners[c + 1] - r.corners[c], r.corners[c + 2] - r.corners[c])));
        return r;
    }();
    return t;
}

inline const std::vector<std::byte>& binaryStl() {
    static const std::vector<std::byte> bytes = [] {
        const Torus& t = torus();
        std::uint32_t count = std::uint32_t(t.normals.size());
        std::vector<std::byte> b(84 + 50 * size_t(count));
        std::memcpy(b.data(), "facet bench torus", 17);
        std::memcpy(b.data() + 80, &count, 4);
        for (size_t f = 0; f < count; ++f) {
            std::byte* p = b.data() + 84 + 50 * f;
            std::memcpy(p, &t.normals[f], 12);
            std::memcpy(p + 12, &t.corners[3 * f], 36);
        }
        return b;
    }();
    return bytes;
}

} // namespace facet::bench
