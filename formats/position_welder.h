// formats/position_welder.h: one index per distinct vertex position (welding).
//
// Contract
// - add(p) returns the index of p in `positions`, appending p first when it is new. Positions
//   are equal when their floats are equal, with no tolerance; +0 and -0 are one position
//   (stored as +0). Indices count from 0 in order of first appearance: same input order, same
//   indices. A NaN equals nothing, so readers reject non-finite coordinates before welding.
// - O(1) amortised per add; memory is sized from expectedPositions and grows (doubling) only
//   when a mesh has more distinct positions than that.
// - A reader that hashes ahead may split add(p) into hash(), prefetch() and addHashed():
//   addHashed(canonical(p), hash(canonical(p))) == add(p). Binary STL hashes a block of
//   corners and prefetches their table slots, so the cache misses overlap.
// - `positions` is for reading; only add()/addHashed() may change it.
// - Thread-safety: one welder per thread; distinct welders are independent.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

class PositionWelder {
public:
    explicit PositionWelder(std::size_t expectedPositions = 0);

    std::uint32_t add(glm::vec3 p);
    static glm::vec3 canonical(glm::vec3 p); // -0 made +0: one position, one hash
    static std::uint64_t hash(glm::vec3 p);  // of a canonical() position
    void prefetch(std::uint64_t h) const;    // starts loading the table slot for hash h
    std::uint32_t addHashed(glm::vec3 p, std::uint64_t h); // p canonical(), h == hash(p)

    std::vector<glm::vec3> positions; // distinct positions, in order of first appearance

private:
    void grow();
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
    std::vector<std::uint32_t> slots; // indices into positions, kEmpty where free
    std::size_t mask = 0;             // slots.size() - 1 (a power of two)
};

// Inline on purpose: add()/addHashed() run once per corner of every mesh read (3 per STL
// facet, 3M for a 1M-facet file) and welding is most of binary STL reading; a call per corner
// would show in bench_stl. The table's layout is explained in position_welder.cpp.

inline glm::vec3 PositionWelder::canonical(glm::vec3 p) {
    if (p.x == 0.0f) p.x = 0.0f;
    if (p.y == 0.0f) p.y = 0.0f;
    if (p.z == 0.0f) p.z = 0.0f;
    return p;
}

inline std::uint64_t PositionWelder::hash(glm::vec3 p) {
    std::uint64_t h = std::uint64_t(std::bit_cast<std::uint32_t>(p.x)) |
                      std::uint64_t(std::bit_cast<std::uint32_t>(p.y)) << 32;
    h ^= std::uint64_t(std::bit_cast<std::uint32_t>(p.z)) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 33; // murmur3 fmix64
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    h ^= h >> 33;
    return h;
}

inline void PositionWelder::prefetch(std::uint64_t h) const {
    __builtin_prefetch(slots.data() + (h & mask));
}

inline std::uint32_t PositionWelder::addHashed(glm::vec3 p, std::uint64_t h) {
    std::size_t slot = h & mask;
    for (;;) {
        std::uint32_t index = slots[slot];
        if (index == kEmpty) break;
        const glm::vec3& q = positions[index];
        if (q.x == p.x && q.y == p.y && q.z == p.z) return index;
        slot = (slot + 1) & mask;
    }
    auto index = static_cast<std::uint32_t>(positions.size());
    slots[slot] = index;
    positions.push_back(p);
    if (positions.size() * 2 > slots.size()) grow();
    return index;
}

inline std::uint32_t PositionWelder::add(glm::vec3 p) {
    p = canonical(p);
    return addHashed(p, hash(p));
}

} // namespace facet
