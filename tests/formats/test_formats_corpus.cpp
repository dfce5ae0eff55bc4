// tests/formats/test_formats_corpus.cpp: every STL of shared/corpus reads with the facet count
// MANIFEST.tsv gives; the ASCII/binary pair gives the same welded mesh; the colour files.
#include "formats/load_error.h"
#include "formats/stl/stl.h"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace facet {
namespace {

const std::string kCorpus = FACET_CORPUS_DIR;

struct Entry {
    std::string name, format;
    std::size_t facets;
};

// MANIFEST.tsv rows whose format is stl-ascii or stl-binary; "N facets..." in column 7.
std::vector<Entry> stlEntries() {
    std::ifstream in(kCorpus + "/MANIFEST.tsv");
    std::vector<Entry> entries;
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line)) {
        std::vector<std::string> cols;
        std::stringstream ss(line);
        std::string col;
        while (std::getline(ss, col, '\t')) cols.push_back(col);
        if (cols.size() < 7 || cols[5].rfind("stl-", 0) != 0) continue;
        entries.push_back({cols[0], cols[5], std::stoul(cols[6])});
    }
    return entries;
}

Scene read(const std::string& name) {
    return readStlFile(kCorpus + "/" + name);
}

TEST(StlCorpus, EveryFileReadsWithTheManifestFacetCount) {
    const auto entries = stlEntries();
    ASSERT_EQ(entries.size(), 19u); // 11 ASCII + 8 binary, README.md
    for (const Entry& e : entries) {
        SCOPED_TRACE(e.name);
        try {
            Scene scene = read(e.name);
            EXPECT_EQ(scene.format, e.format);
            ASSERT_EQ(scene.meshes.size(), 1u);
            checkMesh(scene.meshes[0]);
            EXPECT_EQ(scene.meshes[0].triangleCount(), e.facets);
            EXPECT_EQ(scene.triangleCount(), e.facets);
        } catch (const LoadError& error) {
            ADD_FAILURE() << error.what();
        }
    }
}

TEST(StlCorpus, AsciiAndBinaryPairGiveTheSameWeldedMesh) {
    Scene a = read("threejs_pr2_head_pan_ivcon_ascii.stl");
    Scene b = read("threejs_pr2_head_pan_vcg_binary.stl");
    const Mesh& ma = a.meshes[0];
    const Mesh& mb = b.meshes[0];
    ASSERT_EQ(ma.triangleCount(), 1000u);
    ASSERT_EQ(ma.triangleCount(), mb.triangleCount());
    ASSERT_EQ(ma.positions.size(), mb.positions.size());
    // Same triangles in the same order; positions within float parse (IVCON prints 6 digits).
    for (std::size_t i = 0; i < ma.indices.size(); ++i) {
        const glm::vec3 pa = ma.positions[ma.indices[i]], pb = mb.positions[mb.indices[i]];
        for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(pa[k], pb[k], 1e-5f * std::max(1.0f, std::fabs(pb[k]))) << "corner " << i;
    }
    // The index structure is the same, too.
    EXPECT_EQ(ma.indices, mb.indices);
}

TEST(StlCorpus, ColouredFileHasItsMagicsColours) {
    Scene scene = read("threejs_colored_viscam_binary.stl");
    const Mesh& m = scene.meshes[0];
    ASSERT_EQ(m.colors.size(), m.positions.size());
    std::map<std::uint32_t, std::size_t> perColor;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        glm::u8vec4 c = m.colors[m.indices[3 * t]];
        ++perColor[std::uint32_t(c.r) << 24 | c.g << 16 | c.b << 8 | c.a];
    }
    // Header "COLOR=" 80 00 FF FF; 2117 facets carry 0x01FF (R 31, G 15, B 0), 39 have bit 15
    // set and take the part colour (what three.js's STLLoader shows for this file).
    std::map<std::uint32_t, std::size_t> expected = {{0xFF7B00FFu, 2117}, {0x8000FFFFu, 39}};
    EXPECT_EQ(perColor, expected);
}

TEST(StlCorpus, TeapotAttributeWordsAreNotColours) {
    EXPECT_TRUE(read("trimesh_teapot_blender_attr0x2020_binary.stl").meshes[0].colors.empty());
}

TEST(StlCorpus, SolidWorksBinaryAndEmptyBinary) {
    Scene cube = read("trimesh_unit_cube_solidworks_binary.STL");
    EXPECT_EQ(cube.format, "stl-binary");
    EXPECT_EQ(cube.meshes[0].positions.size(), 24u);
    Scene empty = read("trimesh_empty_blender_binary.stl");
    EXPECT_EQ(empty.meshes[0].triangleCount(), 0u);
}

} // namespace
} // namespace facet
