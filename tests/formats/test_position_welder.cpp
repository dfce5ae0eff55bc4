// tests/formats/test_position_welder.cpp: PositionWelder: exact matching, -0 = +0, growth, and
// the split add (hash, prefetch, addHashed) giving the same indices as add.
#include "formats/position_welder.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace facet {
namespace {

TEST(PositionWelder, ExactMatchOnlyAndGrowth) {
    PositionWelder w(1); // tiny on purpose: grows many times
    std::vector<std::uint32_t> first;
    for (int i = 0; i < 5000; ++i) first.push_back(w.add(glm::vec3(float(i), float(i % 7), 0.5f)));
    for (int i = 0; i < 5000; ++i) EXPECT_EQ(first[i], std::uint32_t(i));
    for (int i = 0; i < 5000; ++i)
        EXPECT_EQ(w.add(glm::vec3(float(i), float(i % 7), 0.5f)), first[i]);
    EXPECT_EQ(w.positions.size(), 5000u);
    EXPECT_EQ(w.add(glm::vec3(0, 0, std::nextafter(0.5f, 1.0f))), 5000u); // one ulp apart
    EXPECT_EQ(w.add(glm::vec3(-0.0f, 0.0f, 0.5f)), 0u);                   // -0 == +0
    EXPECT_FALSE(std::signbit(w.positions[0].x));
}

TEST(PositionWelder, HashedAddEqualsAdd) {
    PositionWelder plain(4), split(4);
    for (int i = 0; i < 1000; ++i) {
        glm::vec3 p(float(i % 13), i % 2 ? -0.0f : 0.0f, float(i % 29) * 0.25f);
        glm::vec3 c = PositionWelder::canonical(p);
        std::uint64_t h = PositionWelder::hash(c);
        split.prefetch(h);
        EXPECT_EQ(split.addHashed(c, h), plain.add(p)) << i;
    }
    EXPECT_EQ(split.positions.size(), plain.positions.size());
    EXPECT_EQ(plain.positions.size(), 13u * 29u);
}

} // namespace
} // namespace facet
