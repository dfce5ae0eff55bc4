#include "formats/check/edge_map.h"

#include "formats/io/file_io.h"

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

namespace facet {

EdgeMap buildEdgeMap(std::span<const std::uint32_t> indices, std::size_t vertexCount,
                     std::span<const std::uint8_t> skipFacet) {
    const std::size_t sideTotal = indices.size() / 3 * 3;
    if (sideTotal >= kNoEdge) throw std::invalid_argument("buildEdgeMap: too many facets");
    if (!skipFacet.empty() && skipFacet.size() != sideTotal / 3)
        throw std::invalid_argument("buildEdgeMap: skipFacet needs one flag per facet");
    auto used = [&](std::size_t side) {
        if (!skipFacet.empty() && skipFacet[side / 3]) return false;
        const std::uint32_t a = indices[side], b = sideEnd(indices, std::uint32_t(side));
        if (a >= vertexCount || b >= vertexCount)
            throw std::invalid_argument("buildEdgeMap: index out of range");
        return a != b;
    };

    // Counting sort of the sides by their low vertex: bucket v holds the sides whose lower
    // end is v, each as (high << 32 | side), so that sorting a bucket groups its edges and
    // orders each edge's sides by facet.
    std::vector<std::uint32_t> bucketStart(vertexCount + 1, 0);
    for (std::size_t s = 0; s < sideTotal; ++s)
        if (used(s)) ++bucketStart[std::min(indices[s], sideEnd(indices, std::uint32_t(s))) + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) bucketStart[v + 1] += bucketStart[v];
    const std::size_t usedSides = bucketStart[vertexCount];
    // Not value-initialised: every entry is written before it is read, and zeroing 8 bytes per
    // side would cost a pass over memory that the page faults pay for anyway.
    const std::unique_ptr<std::uint64_t[]> keys(new std::uint64_t[usedSides]);
    adviseHugePages(keys.get(), usedSides * sizeof(std::uint64_t));
    {
        std::vector<std::uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
        for (std::size_t s = 0; s < sideTotal; ++s) {
            if (!used(s)) continue;
            const std::uint32_t a = indices[s], b = sideEnd(indices, std::uint32_t(s));
            const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
            keys[fill[lo]++] = std::uint64_t(hi) << 32 | s;
        }
    }

    EdgeMap map;
    reserveHuge(map.sides, usedSides);
    map.sides.resize(usedSides);
    reserveHuge(map.sideEdge, sideTotal);
    map.sideEdge.assign(sideTotal, kNoEdge);
    // A closed mesh has half as many edges as sides.
    map.low.reserve(usedSides / 2 + 1);
    map.high.reserve(usedSides / 2 + 1);
    map.firstSide.reserve(usedSides / 2 + 2);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::size_t begin = bucketStart[v], end = bucketStart[v + 1];
        // Buckets hold about 3 sides: insertion sort, std::sort for the rare big fan.
        if (end - begin > 32) {
            std::sort(keys.get() + begin, keys.get() + end);
        } else {
            for (std::size_t i = begin + 1; i < end; ++i) {
                const std::uint64_t k = keys[i];
                std::size_t j = i;
                for (; j > begin && keys[j - 1] > k; --j) keys[j] = keys[j - 1];
                keys[j] = k;
            }
        }
        for (std::size_t i = begin; i < end; ++i) {
            const auto high = std::uint32_t(keys[i] >> 32);
            const auto side = std::uint32_t(keys[i]);
            if (i == begin || std::uint32_t(keys[i - 1] >> 32) != high) {
                map.low.push_back(std::uint32_t(v));
                map.high.push_back(high);
                map.firstSide.push_back(std::uint32_t(i));
            }
            map.sides[i] = side;
            map.sideEdge[side] = std::uint32_t(map.low.size() - 1);
        }
    }
    map.firstSide.push_back(std::uint32_t(usedSides));
    return map;
}

std::vector<std::uint32_t> duplicateFacets(std::span<const std::uint32_t> indices,
                                           const EdgeMap& edges,
                                           std::span<const std::uint8_t> skipFacet) {
    const std::size_t facets = indices.size() / 3;
    std::vector<std::uint32_t> duplicateOf(facets, kNoFacet);
    auto skipped = [&](std::uint32_t f) { return !skipFacet.empty() && skipFacet[f]; };
    auto sortedCorners = [&](std::uint32_t f) {
        std::array<std::uint32_t, 3> v = {indices[3 * std::size_t(f)],
                                          indices[3 * std::size_t(f) + 1],
                                          indices[3 * std::size_t(f) + 2]};
        std::sort(v.begin(), v.end());
        return v;
    };
    for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
        const std::uint32_t first = edges.firstSide[e], count = edges.sideCount(e);
        // The sides are in facet order, so the earliest twin comes first.
        for (std::uint32_t j = 1; j < count; ++j) {
            const std::uint32_t g = edges.sides[first + j] / 3;
            if (skipped(g) || duplicateOf[g] != kNoFacet) continue;
            const std::array<std::uint32_t, 3> cg = sortedCorners(g);
            if (cg[0] != edges.low[e] || cg[1] != edges.high[e]) continue;
            for (std::uint32_t i = 0; i < j; ++i) {
                const std::uint32_t f = edges.sides[first + i] / 3;
                if (f != g && !skipped(f) && sortedCorners(f) == cg) {
                    duplicateOf[g] = f;
                    break;
                }
            }
        }
    }
    return duplicateOf;
}

} // namespace facet
