// formats/check/stored_facets.h and formats/stl/stl.h readStlFacets: the facets as the file
// stores them, for STL (ASCII, binary, gzip) and per VRML shape.
#include "formats/check/mesh_check.h"
#include "formats/check/stored_facets.h"
#include "formats/load_error.h"
#include "formats/stl/stl.h"
#include "tests/formats/check_meshes.h"

#include <cstring>
#include <gtest/gtest.h>
#include <zlib.h>

namespace facet::test {
namespace {

std::span<const std::byte> bytesOf(const std::string& text) {
    return {reinterpret_cast<const std::byte*>(text.data()), text.size()};
}

std::string binaryStl(const std::vector<TestFacet>& facets) {
    std::string s(80, ' ');
    const auto count = std::uint32_t(facets.size());
    s.append(reinterpret_cast<const char*>(&count), 4);
    for (const TestFacet& f : facets) {
        for (glm::vec3 v : {f.normal, f.a, f.b, f.c})
            s.append(reinterpret_cast<const char*>(&v), 12);
        s.append(2, '\0');
    }
    return s;
}

std::string gzip(const std::string& data) {
    z_stream z{};
    EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 31, 8, Z_DEFAULT_STRATEGY), Z_OK); // 31: gzip
    std::string out(deflateBound(&z, uLong(data.size())) + 32, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = uInt(data.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

void expectCubePart(const FacetPart& p, const std::vector<TestFacet>& facets) {
    ASSERT_EQ(p.facetCount(), facets.size());
    EXPECT_EQ(p.positions.size(), 8u);
    ASSERT_EQ(p.fileNormals.size(), facets.size());
    for (std::size_t f = 0; f < facets.size(); ++f) {
        EXPECT_EQ(p.positions[p.indices[3 * f]], facets[f].a);
        EXPECT_EQ(p.positions[p.indices[3 * f + 1]], facets[f].b);
        EXPECT_EQ(p.positions[p.indices[3 * f + 2]], facets[f].c);
        EXPECT_EQ(p.fileNormals[f], facets[f].normal);
    }
}

TEST(StoredFacets, AsciiStlInFileOrder) {
    std::vector<TestFacet> facets = cube();
    facets[3].normal = glm::vec3(0, 0, 0.5f); // stored as it is, not recomputed
    const std::string text = asciiStl(facets);
    const StoredFacets stored = readStoredFacets(bytesOf(text), "cube.stl");
    EXPECT_EQ(stored.format, "stl-ascii");
    ASSERT_EQ(stored.parts.size(), 1u);
    EXPECT_EQ(stored.parts[0].label, "");
    expectCubePart(stored.parts[0], facets);
    EXPECT_TRUE(stored.warnings.empty());
}

TEST(StoredFacets, BinaryAndGzipStlAlike) {
    std::vector<TestFacet> facets = cube();
    const std::string binary = binaryStl(facets);
    const StoredFacets stored = readStoredFacets(bytesOf(binary), "cube.stl");
    EXPECT_EQ(stored.format, "stl-binary");
    ASSERT_EQ(stored.parts.size(), 1u);
    expectCubePart(stored.parts[0], facets);
    const StoredFacets inflated = readStoredFacets(bytesOf(gzip(binary)), "cube.stl.gz");
    EXPECT_EQ(inflated.format, "stl-binary");
    ASSERT_EQ(inflated.parts.size(), 1u);
    EXPECT_EQ(inflated.parts[0].indices, stored.parts[0].indices);
}

TEST(StoredFacets, StlFacetsAsDisplayedAreTheSamePositions) {
    // readStlFacets welds exactly as readStl does: the same distinct positions.
    const std::string binary = binaryStl(cube());
    const StlFacets facets = readStlFacets(bytesOf(binary), "cube.stl");
    const Scene scene = readStl(bytesOf(binary), "cube.stl", StlOptions{.creaseAngleDegrees = 0});
    for (std::size_t i = 0; i < scene.meshes[0].indices.size(); ++i)
        EXPECT_EQ(scene.meshes[0].positions[scene.meshes[0].indices[i]],
                  facets.positions[facets.indices[i]]);
}

TEST(StoredFacets, NonFiniteNormalIsZeroWithAWarning) {
    std::string text = asciiStl(cube());
    const std::size_t at = text.find("facet normal") + 13;
    text.replace(at, text.find('\n', at) - at, "nan 0 0");
    const StlFacets facets = readStlFacets(bytesOf(text), "n.stl");
    EXPECT_EQ(facets.normals[0], glm::vec3(0));
    ASSERT_EQ(facets.warnings.size(), 1u);
    EXPECT_NE(facets.warnings[0].find("n.stl:2:"), std::string::npos) << facets.warnings[0];

    std::string binary = binaryStl(cube());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(binary.data() + 84 + 50 * 2, &nan, 4);
    binary += "xyz"; // and trailing bytes
    const StlFacets b = readStlFacets(bytesOf(binary), "b.stl");
    EXPECT_EQ(b.normals[2], glm::vec3(0));
    EXPECT_EQ(b.warnings.size(), 2u);
}

TEST(StoredFacets, StlErrorsAsTheReader) {
    std::string binary = binaryStl(cube());
    binary.resize(binary.size() - 10);
    EXPECT_THROW(readStlFacets(bytesOf(binary), "t.stl"), LoadError);
    EXPECT_THROW(readStoredFacets(bytesOf(std::string()), "e.stl"), LoadError);
    std::string nanVertex = asciiStl(cube());
    nanVertex.replace(nanVertex.find("vertex") + 7, 1, "nan");
    EXPECT_THROW(readStlFacets(bytesOf(nanVertex), "v.stl"), LoadError);
}

TEST(StoredFacets, VrmlPerShapeInWorldCoordinates) {
    // Shape 1: a quad (2 triangles); shape 2: a closed tetrahedron under a mirroring
    // transform, corners swapped as the STL writer swaps them so that it faces outward.
    const std::string text = R"(#VRML V2.0 utf8
Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }
                                   coordIndex [ 0 1 2 3 -1 ] } }
Transform { scale -1 1 1 translation 5 0 0 children [
  Shape { geometry IndexedFaceSet {
    coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, 0 0 1 ] }
    coordIndex [ 0 2 1 -1, 0 1 3 -1, 0 3 2 -1, 1 2 3 -1 ] } } ] }
)";
    const StoredFacets stored = readStoredFacets(bytesOf(text), "t.wrl");
    EXPECT_EQ(stored.format, "vrml2");
    ASSERT_EQ(stored.parts.size(), 2u);
    EXPECT_EQ(stored.parts[0].label, "shape 1");
    EXPECT_EQ(stored.parts[0].facetCount(), 2u);
    EXPECT_EQ(stored.parts[0].positions.size(), 4u);
    EXPECT_TRUE(stored.parts[0].fileNormals.empty());
    EXPECT_EQ(stored.parts[1].label, "shape 2");
    const PartReport tetrahedron = checkFacetPart(stored.parts[1]);
    EXPECT_TRUE(tetrahedron.closed);
    ASSERT_TRUE(tetrahedron.volume.has_value());
    EXPECT_NEAR(*tetrahedron.volume, 1.0 / 6.0, 1e-12);
    EXPECT_EQ(tetrahedron.bounds.min, glm::vec3(4, 0, 0));
    EXPECT_EQ(tetrahedron.bounds.max, glm::vec3(5, 1, 1));
}

} // namespace
} // namespace facet::test
