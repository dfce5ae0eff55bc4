// tools/make_sample.cpp: generates samples/bracket.stl, the project's own sample model.
//
// A machined flange: a 120 x 50 x 10 mm plate with four 9 mm through-holes, and a boss
// (radius 12, 40 mm high) with a 12 mm bore, joined to the plate by a 4 mm fillet. Z is up
// (render it with --up +Z). Sharp edges (plate, holes, boss top) and round surfaces (boss,
// fillet, bore) meet, so crease-angle smoothing and flat vs smooth shading both show.
//
// The mesh is closed and consistently oriented (counter-clockwise seen from outside): every
// vertex is computed by one function from integer grid or ring indices, so shared vertices
// are bit-identical and the STL reader welds them; the generator checks that every directed
// edge has exactly one opposite before it writes. Output: binary STL, deterministic bytes.
//
// Usage: facet_make_sample OUT.stl          write the model
//        facet_make_sample --check FILE.stl exit 0 when FILE has exactly these bytes
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/glm.hpp>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Dimensions in mm.
constexpr double kGrid = 0.625;     // flat faces are meshed on this grid
constexpr double kPlateTop = 10.0;  // the plate spans z = 0 .. kPlateTop
constexpr double kHoleRadius = 4.5; // the four mounting holes
constexpr int kHoleSegments = 96;
constexpr double kBossRadius = 12.0; // boss, centred on the origin
constexpr double kBossTop = 40.0;
constexpr double kBoreRadius = 6.0;
constexpr double kFilletRadius = 4.0;
constexpr int kFilletSteps = 16;
constexpr int kBossSegments = 256;

// Plate cells in grid units (x: -60 -35 -25 25 35 60 mm, y: -25 0 25 mm).
constexpr std::array<int, 6> kCellX{-96, -56, -40, 40, 56, 96};
constexpr std::array<int, 3> kCellY{-40, 0, 40};

struct Triangle {
    glm::vec3 a, b, c;
};

std::vector<Triangle> triangles;

glm::vec3 gridPoint(int ix, int iy, double z) {
    return glm::vec3(static_cast<float>(ix * kGrid), static_cast<float>(iy * kGrid),
                     static_cast<float>(z));
}

glm::vec3 ringPoint(double cx, double cy, double radius, int i, int segments, double z) {
    i %= segments; // the seam vertex is the same vertex as the first one
    double angle = 2.0 * kPi * i / segments;
    return glm::vec3(static_cast<float>(cx + radius * std::cos(angle)),
                     static_cast<float>(cy + radius * std::sin(angle)), static_cast<float>(z));
}

// Adds the triangle turned so that its normal points along `outward`.
void emit(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 outward) {
    glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    if (glm::dot(n, n) == 0) return; // degenerate: nothing to draw
    if (glm::dot(n, glm::dvec3(outward)) < 0) std::swap(b, c);
    triangles.push_back({a, b, c});
}

// The boundary of a cell [ix0, ix1] x [iy0, iy1], counter-clockwise, one point per grid step.
std::vector<glm::vec3> cellBoundary(int ix0, int ix1, int iy0, int iy1, double z) {
    std::vector<glm::vec3> p;
    for (int ix = ix0; ix < ix1; ++ix) p.push_back(gridPoint(ix, iy0, z));
    for (int iy = iy0; iy < iy1; ++iy) p.push_back(gridPoint(ix1, iy, z));
    for (int ix = ix1; ix > ix0; --ix) p.push_back(gridPoint(ix, iy1, z));
    for (int iy = iy1; iy > iy0; --iy) p.push_back(gridPoint(ix0, iy, z));
    return p;
}

// A flat cell without a hole: the grid's squares, two triangles each.
void plainCell(int ix0, int ix1, int iy0, int iy1, double z, glm::vec3 outward) {
    for (int ix = ix0; ix < ix1; ++ix)
        for (int iy = iy0; iy < iy1; ++iy) {
            glm::vec3 p00 = gridPoint(ix, iy, z), p10 = gridPoint(ix + 1, iy, z);
            glm::vec3 p01 = gridPoint(ix, iy + 1, z), p11 = gridPoint(ix + 1, iy + 1, z);
            emit(p00, p10, p11, outward);
            emit(p00, p11, p01, outward);
        }
}

// A flat cell with a round opening: the boundary loop and the circle are zipped together in
// the order of their angles around the centre (both loops are star-shaped from it).
void cellWithOpening(int ix0, int ix1, int iy0, int iy1, double cx, double cy, double radius,
                     int segments, double z, glm::vec3 outward) {
    std::vector<glm::vec3> boundary = cellBoundary(ix0, ix1, iy0, iy1, z);
    const std::size_t n = boundary.size();
    std::vector<double> angle(n);
    std::size_t start = 0;
    for (std::size_t k = 0; k < n; ++k) {
        angle[k] = std::atan2(boundary[k].y - cy, boundary[k].x - cx);
        if (angle[k] < 0) angle[k] += 2 * kPi;
        if (angle[k] < angle[start]) start = k;
    }
    auto boundaryAngle = [&](std::size_t j) { // unwrapped, increasing from angle[start]
        double a = angle[(start + j) % n];
        return a < angle[start] || (j == n) ? a + 2 * kPi : a;
    };
    auto boundaryPoint = [&](std::size_t j) { return boundary[(start + j) % n]; };
    int i = 0;
    std::size_t j = 0;
    while (i < segments || j < n) {
        double nextCircle =
            i < segments ? 2.0 * kPi * (i + 1) / segments : std::numeric_limits<double>::infinity();
        double nextBoundary =
            j < n ? boundaryAngle(j + 1) : std::numeric_limits<double>::infinity();
        if (nextCircle <= nextBoundary) {
            emit(ringPoint(cx, cy, radius, i, segments, z),
                 ringPoint(cx, cy, radius, i + 1, segments, z), boundaryPoint(j), outward);
            ++i;
        } else {
            emit(ringPoint(cx, cy, radius, i, segments, z), boundaryPoint(j), boundaryPoint(j + 1),
                 outward);
            ++j;
        }
    }
}

// A surface of revolution about the vertical axis through (cx, cy): the profile is a list of
// (radius, z) points; walking along it, the material is on the left of the (r, z) plane, so
// the outward normal of a step (dr, dz) is (dz, -dr).
void revolve(double cx, double cy, const std::vector<glm::dvec2>& profile, int segments) {
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
        glm::dvec2 p = profile[k], q = profile[k + 1];
        glm::dvec2 normal2(q.y - p.y, -(q.x - p.x));
        for (int i = 0; i < segments; ++i) {
            double mid = 2.0 * kPi * (i + 0.5) / segments;
            glm::vec3 outward(static_cast<float>(normal2.x * std::cos(mid)),
                              static_cast<float>(normal2.x * std::sin(mid)),
                              static_cast<float>(normal2.y));
            glm::vec3 p0 = ringPoint(cx, cy, p.x, i, segments, p.y);
            glm::vec3 p1 = ringPoint(cx, cy, p.x, i + 1, segments, p.y);
            glm::vec3 q0 = ringPoint(cx, cy, q.x, i, segments, q.y);
            glm::vec3 q1 = ringPoint(cx, cy, q.x, i + 1, segments, q.y);
            emit(p0, p1, q1, outward);
            emit(p0, q1, q0, outward);
        }
    }
}

void buildBracket() {
    const glm::vec3 up(0, 0, 1), down(0, 0, -1);
    const double holeX = 47.5, holeY = 12.5;

    // Top and bottom faces of the plate, cell by cell.
    for (int col = 0; col < 5; ++col) {
        if (col == 2) { // the middle cell: boss on top, bore underneath
            int ix0 = kCellX[2], ix1 = kCellX[3], iy0 = kCellY[0], iy1 = kCellY[2];
            cellWithOpening(ix0, ix1, iy0, iy1, 0, 0, kBossRadius + kFilletRadius, kBossSegments,
                            kPlateTop, up);
            cellWithOpening(ix0, ix1, iy0, iy1, 0, 0, kBoreRadius, kBossSegments, 0, down);
            continue;
        }
        for (int row = 0; row < 2; ++row) {
            int ix0 = kCellX[col], ix1 = kCellX[col + 1], iy0 = kCellY[row], iy1 = kCellY[row + 1];
            if (col == 0 || col == 4) {
                double cx = col == 0 ? -holeX : holeX, cy = row == 0 ? -holeY : holeY;
                cellWithOpening(ix0, ix1, iy0, iy1, cx, cy, kHoleRadius, kHoleSegments, kPlateTop,
                                up);
                cellWithOpening(ix0, ix1, iy0, iy1, cx, cy, kHoleRadius, kHoleSegments, 0, down);
                // The hole's wall, facing its axis.
                revolve(cx, cy, {{kHoleRadius, kPlateTop}, {kHoleRadius, 0}}, kHoleSegments);
            } else {
                plainCell(ix0, ix1, iy0, iy1, kPlateTop, up);
                plainCell(ix0, ix1, iy0, iy1, 0, down);
            }
        }
    }

    // The plate's four sides.
    const int x0 = kCellX.front(), x1 = kCellX.back(), y0 = kCellY.front(), y1 = kCellY.back();
    auto wall = [](glm::vec3 a, glm::vec3 b, glm::vec3 outward) {
        glm::vec3 aTop(a.x, a.y, static_cast<float>(kPlateTop)),
            bTop(b.x, b.y, static_cast<float>(kPlateTop));
        emit(a, b, bTop, outward);
        emit(a, bTop, aTop, outward);
    };
    for (int ix = x0; ix < x1; ++ix) {
        wall(gridPoint(ix, y0, 0), gridPoint(ix + 1, y0, 0), {0, -1, 0});
        wall(gridPoint(ix, y1, 0), gridPoint(ix + 1, y1, 0), {0, 1, 0});
    }
    for (int iy = y0; iy < y1; ++iy) {
        wall(gridPoint(x0, iy, 0), gridPoint(x0, iy + 1, 0), {-1, 0, 0});
        wall(gridPoint(x1, iy, 0), gridPoint(x1, iy + 1, 0), {1, 0, 0});
    }

    // The boss: fillet (quarter circle about (R + f, top + f)), cylinder, flat top, bore.
    std::vector<glm::dvec2> profile;
    for (int k = 0; k <= kFilletSteps; ++k) {
        double phi = 0.5 * kPi * k / kFilletSteps;
        profile.push_back({kBossRadius + kFilletRadius - kFilletRadius * std::sin(phi),
                           kPlateTop + kFilletRadius - kFilletRadius * std::cos(phi)});
    }
    profile.push_back({kBossRadius, kBossTop});
    profile.push_back({kBoreRadius, kBossTop});
    profile.push_back({kBoreRadius, 0.0});
    revolve(0, 0, profile, kBossSegments);
}

// Every directed edge must meet its opposite exactly once: closed and consistently oriented.
bool isClosedAndOriented(std::string& problem) {
    using Key = std::tuple<float, float, float>;
    std::map<Key, std::uint32_t> ids;
    auto id = [&](glm::vec3 p) {
        auto [it, inserted] =
            ids.try_emplace(Key{p.x, p.y, p.z}, static_cast<std::uint32_t>(ids.size()));
        return it->second;
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const Triangle& t : triangles) {
        std::uint32_t a = id(t.a), b = id(t.b), c = id(t.c);
        ++edges[{a, b}];
        ++edges[{b, c}];
        ++edges[{c, a}];
    }
    for (const auto& [edge, count] : edges) {
        auto opposite = edges.find({edge.second, edge.first});
        if (count != 1 || opposite == edges.end() || opposite->second != 1) {
            problem = "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                      " used " + std::to_string(count) + " times, its opposite " +
                      std::to_string(opposite == edges.end() ? 0 : opposite->second);
            return false;
        }
    }
    return true;
}

void putU32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void putF32(std::vector<unsigned char>& out, float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    putU32(out, bits);
}

std::vector<unsigned char> binaryStl() {
    std::vector<unsigned char> out;
    char header[80] = {};
    std::snprintf(header, sizeof header,
                  "facet sample bracket, generated by tools/make_sample.cpp");
    out.insert(out.end(), header, header + 80);
    putU32(out, static_cast<std::uint32_t>(triangles.size()));
    for (const Triangle& t : triangles) {
        glm::dvec3 n = glm::normalize(
            glm::cross(glm::dvec3(t.b) - glm::dvec3(t.a), glm::dvec3(t.c) - glm::dvec3(t.a)));
        for (int i = 0; i < 3; ++i) putF32(out, static_cast<float>(n[i]));
        for (glm::vec3 p : {t.a, t.b, t.c})
            for (int i = 0; i < 3; ++i) putF32(out, p[i]);
        out.push_back(0); // attribute byte count: no colour
        out.push_back(0);
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    bool check = argc == 3 && std::string(argv[1]) == "--check";
    if (!(argc == 2 || check)) {
        std::fprintf(stderr, "usage: %s OUT.stl | --check FILE.stl\n", argv[0]);
        return 2;
    }
    const char* path = argv[argc - 1];
    buildBracket();
    std::string problem;
    if (!isClosedAndOriented(problem)) {
        std::fprintf(stderr, "make_sample: the mesh is not closed: %s\n", problem.c_str());
        return 1;
    }
    std::vector<unsigned char> bytes = binaryStl();
    if (check) {
        std::ifstream in(path, std::ios::binary);
        std::vector<unsigned char> existing((std::istreambuf_iterator<char>(in)),
                                            std::istreambuf_iterator<char>());
        if (existing != bytes) {
            std::fprintf(stderr,
                         "%s differs from what tools/make_sample.cpp generates; run "
                         "`ninja sample`\n",
                         path);
            return 1;
        }
        return 0;
    }
    std::FILE* f = std::fopen(path, "wb");
    if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() ||
        std::fclose(f) != 0) {
        std::fprintf(stderr, "make_sample: cannot write %s\n", path);
        return 1;
    }
    std::printf("wrote %s: %zu triangles, %zu bytes\n", path, triangles.size(), bytes.size());
    return 0;
}
