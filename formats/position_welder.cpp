#include "formats/position_welder.h"

#include "formats/io/file_io.h"

namespace facet {

// The table: open addressing with linear probing in one flat array of indices into
// `positions` (kEmpty where free), a power of two in size, kept at most half full (doubled and
// rehashed when half full) so that probe runs stay short. One flat array rather than a node
// per entry: no allocation per position, and a lookup is one random cache line. The table is
// far bigger than the caches for a large mesh and its slots are random, which is why a reader
// that hashes some tens of positions ahead and prefetches their slots (prefetch()) overlaps
// those cache misses instead of waiting for each in turn: the weld is otherwise dominated by
// them. reserveHuge: the table and the positions are touched first here, at random; huge
// pages halve that first-touch cost (formats/io/file_io.h).

PositionWelder::PositionWelder(std::size_t expectedPositions) {
    std::size_t capacity = 16;
    while (capacity < expectedPositions * 2) capacity *= 2;
    reserveHuge(slots, capacity);
    slots.assign(capacity, kEmpty);
    mask = capacity - 1;
    reserveHuge(positions, expectedPositions);
}

void PositionWelder::grow() {
    std::size_t capacity = slots.size() * 2;
    std::vector<std::uint32_t> bigger;
    reserveHuge(bigger, capacity);
    bigger.assign(capacity, kEmpty);
    mask = capacity - 1;
    for (std::uint32_t i = 0; i < positions.size(); ++i) {
        std::size_t slot = hash(positions[i]) & mask;
        while (bigger[slot] != kEmpty) slot = (slot + 1) & mask;
        bigger[slot] = i;
    }
    slots.swap(bigger);
}

} // namespace facet
