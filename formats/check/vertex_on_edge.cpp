#include "formats/check/vertex_on_edge.h"

#include "formats/io/file_io.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <system_error>
#include <thread>

namespace facet {

namespace {

constexpr int kAxisBits = 21; // cells per axis < 2^21, so a cell packs into 63 bits
constexpr double kMaxCellsPerAxis = double(1 << 20);
// Cell size in mean edge lengths: a piece of an edge then spans 1 or 2 cells per axis, each
// holding a few vertices (measured on bench/bench_check.cpp's torus: 1 and 3 are slower).
constexpr double kCellEdges = 2.0;
// Edges per thread below which one thread is cheaper.
constexpr std::size_t kEdgesPerThread = 100000;

using DVec3 = glm::dvec3;

struct VertexGrid {
    DVec3 origin{0};
    double cell = 1;
    double inverseCell = 1;
    std::uint64_t mask = 0;
    // The vertices grouped by bucket (ascending within one), with what the test reads, so
    // that a bucket is one run of memory.
    struct Entry {
        glm::vec3 position;
        std::uint32_t vertex;
        std::uint64_t cell; // packed cell coordinates (buckets are shared by several cells)
    };
    std::vector<std::uint32_t> bucketStart; // mask + 2 entries
    std::vector<Entry> entries;

    glm::i64vec3 cellOf(DVec3 p) const {
        DVec3 c = glm::floor((p - origin) * inverseCell);
        c = glm::clamp(c, DVec3(0), DVec3(kMaxCellsPerAxis + 1));
        return glm::i64vec3(c);
    }
    static std::uint64_t pack(glm::i64vec3 c) {
        return std::uint64_t(c.x) | std::uint64_t(c.y) << kAxisBits |
               std::uint64_t(c.z) << (2 * kAxisBits);
    }
    std::uint64_t bucketOf(std::uint64_t key) const {
        key ^= key >> 33; // murmur3 fmix64, as formats/position_welder.h
        key *= 0xFF51AFD7ED558CCDull;
        key ^= key >> 33;
        key *= 0xC4CEB9FE1A85EC53ull;
        key ^= key >> 33;
        return key & mask;
    }
};

VertexGrid buildGrid(std::span<const glm::vec3> positions, DVec3 origin, double cell) {
    VertexGrid grid;
    grid.origin = origin;
    grid.cell = cell;
    grid.inverseCell = 1.0 / cell;
    const std::size_t buckets = std::bit_ceil(std::max<std::size_t>(2 * positions.size(), 16));
    grid.mask = buckets - 1;
    grid.bucketStart.assign(buckets + 1, 0);
    std::vector<std::uint64_t> cellOfVertex(positions.size());
    std::vector<std::uint32_t> bucketOfVertex(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        cellOfVertex[v] = VertexGrid::pack(grid.cellOf(DVec3(positions[v])));
        bucketOfVertex[v] = std::uint32_t(grid.bucketOf(cellOfVertex[v]));
        ++grid.bucketStart[bucketOfVertex[v] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) grid.bucketStart[b + 1] += grid.bucketStart[b];
    reserveHuge(grid.entries, positions.size());
    grid.entries.resize(positions.size());
    std::vector<std::uint32_t> fill(grid.bucketStart.begin(), grid.bucketStart.end() - 1);
    for (std::size_t v = 0; v < positions.size(); ++v)
        grid.entries[fill[bucketOfVertex[v]]++] = {positions[v], std::uint32_t(v), cellOfVertex[v]};
    return grid;
}

bool cornerOfEdgeFacets(std::span<const std::uint32_t> indices, const EdgeMap& edges,
                        std::size_t edge, std::uint32_t vertex) {
    for (std::uint32_t i = edges.firstSide[edge]; i < edges.firstSide[edge + 1]; ++i) {
        const std::size_t facet = edges.sides[i] / 3;
        if (indices[3 * facet] == vertex || indices[3 * facet + 1] == vertex ||
            indices[3 * facet + 2] == vertex)
            return true;
    }
    return false;
}

// The pairs of the edges candidates[begin, end).
VerticesOnEdges walkEdges(std::span<const glm::vec3> positions,
                          std::span<const std::uint32_t> indices, const EdgeMap& edges,
                          std::span<const std::uint32_t> candidates, const VertexGrid& grid,
                          double distance, std::size_t maxFirst, std::size_t begin,
                          std::size_t end) {
    VerticesOnEdges result;
    const double cell = grid.cell;
    const double distance2 = distance * distance;
    for (std::size_t c = begin; c < end; ++c) {
        const std::uint32_t e = candidates[c];
        const std::uint32_t low = edges.low[e], high = edges.high[e];
        const DVec3 a(positions[low]), b(positions[high]);
        const DVec3 d = b - a;
        const double length2 = glm::dot(d, d);
        const double length = std::sqrt(length2);
        const double inverseLength2 = 1.0 / length2;
        if (!(length > 2 * distance)) continue; // no interior beyond `distance` from both ends
        // Pieces of at most one cell; a vertex is tested in the piece its projection falls in.
        const auto pieces = std::int64_t(std::clamp(std::ceil(length / cell), 1.0, 65536.0));
        for (std::int64_t piece = 0; piece < pieces; ++piece) {
            const DVec3 p0 = a + d * (double(piece) / double(pieces));
            const DVec3 p1 = a + d * (double(piece + 1) / double(pieces));
            const glm::i64vec3 c0 = grid.cellOf(glm::min(p0, p1) - DVec3(distance));
            const glm::i64vec3 c1 = grid.cellOf(glm::max(p0, p1) + DVec3(distance));
            for (std::int64_t z = c0.z; z <= c1.z; ++z)
                for (std::int64_t y = c0.y; y <= c1.y; ++y)
                    for (std::int64_t x = c0.x; x <= c1.x; ++x) {
                        const std::uint64_t key = VertexGrid::pack({x, y, z});
                        const std::uint64_t bucket = grid.bucketOf(key);
                        for (std::uint32_t i = grid.bucketStart[bucket];
                             i < grid.bucketStart[bucket + 1]; ++i) {
                            const VertexGrid::Entry& entry = grid.entries[i];
                            const std::uint32_t v = entry.vertex;
                            if (entry.cell != key || v == low || v == high) continue;
                            const DVec3 w = DVec3(entry.position) - a;
                            const double t = glm::dot(w, d) * inverseLength2;
                            if (!(t >= 0 && t <= 1)) continue;
                            const auto vertexPiece =
                                std::min(pieces - 1, std::int64_t(t * double(pieces)));
                            if (vertexPiece != piece) continue;
                            const double along = t * length;
                            if (along <= distance || length - along <= distance) continue;
                            const DVec3 off = w - d * t;
                            if (glm::dot(off, off) > distance2) continue;
                            if (cornerOfEdgeFacets(indices, edges, e, v)) continue;
                            if (result.first.size() < maxFirst) result.first.push_back({v, e});
                            ++result.count;
                        }
                    }
        }
    }
    return result;
}

} // namespace

VerticesOnEdges findVerticesOnEdges(std::span<const glm::vec3> positions,
                                    std::span<const std::uint32_t> indices, const EdgeMap& edges,
                                    double distance, std::size_t maxFirst) {
    VerticesOnEdges result;
    std::vector<std::uint32_t> candidates; // edges without exactly two facets
    for (std::size_t e = 0; e < edges.edgeCount(); ++e)
        if (edges.sideCount(e) != 2) candidates.push_back(std::uint32_t(e));
    if (positions.empty() || candidates.empty()) return result;
    DVec3 lo(positions[0]), hi(positions[0]);
    for (glm::vec3 p : positions) {
        lo = glm::min(lo, DVec3(p));
        hi = glm::max(hi, DVec3(p));
    }
    double lengthSum = 0;
    for (std::size_t e = 0; e < edges.edgeCount(); ++e)
        lengthSum += glm::length(DVec3(positions[edges.high[e]]) - DVec3(positions[edges.low[e]]));
    // Cells about an edge long hold a few vertices on any surface mesh; never so small that
    // the cell numbers overflow, nor smaller than the distance (a piece then spans <= 3 cells).
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double cell = std::max({kCellEdges * lengthSum / double(edges.edgeCount()),
                                  extent / kMaxCellsPerAxis, 2 * distance, 1e-30});
    const DVec3 origin = lo - DVec3(cell);
    const VertexGrid grid = buildGrid(positions, origin, cell);

    // Two halves of the edges on two threads, merged in edge order: the same result as one.
    const std::size_t edgeCount = candidates.size();
    const std::size_t middle = edgeCount >= 2 * kEdgesPerThread ? edgeCount / 2 : edgeCount;
    VerticesOnEdges second;
    {
        std::jthread helper;
        if (middle < edgeCount) {
            try {
                helper = std::jthread([&] {
                    second = walkEdges(positions, indices, edges, candidates, grid, distance,
                                       maxFirst, middle, edgeCount);
                });
            } catch (const std::system_error&) {
                second = walkEdges(positions, indices, edges, candidates, grid, distance, maxFirst,
                                   middle, edgeCount);
            }
        }
        result =
            walkEdges(positions, indices, edges, candidates, grid, distance, maxFirst, 0, middle);
    }
    result.count += second.count;
    for (const VertexOnEdge& hit : second.first)
        if (result.first.size() < maxFirst) result.first.push_back(hit);
    return result;
}

} // namespace facet
