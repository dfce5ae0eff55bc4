// tests/formats/test_stl.cpp: the STL reader: detection, parsing, errors with places, colours,
// welding and normals. Inputs are built in memory here or read from tests/data/stl/.
#include "formats/load_error.h"
#include "formats/stl/stl.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace facet {
namespace {

struct Facet {
    glm::vec3 normal;
    glm::vec3 v[3];
    std::uint16_t attribute = 0;
};

std::vector<std::byte> binaryStl(const std::string& header, const std::vector<Facet>& facets,
                                 std::int64_t countOverride = -1) {
    std::vector<std::byte> b(84 + 50 * facets.size());
    std::string h = header;
    h.resize(80, ' ');
    std::memcpy(b.data(), h.data(), 80);
    std::uint32_t count =
        countOverride >= 0 ? std::uint32_t(countOverride) : std::uint32_t(facets.size());
    std::memcpy(b.data() + 80, &count, 4);
    for (std::size_t i = 0; i < facets.size(); ++i) {
        std::byte* p = b.data() + 84 + 50 * i;
        std::memcpy(p, &facets[i].normal, 12);
        std::memcpy(p + 12, facets[i].v, 36);
        std::memcpy(p + 48, &facets[i].attribute, 2);
    }
    return b;
}

std::span<const std::byte> bytesOf(const std::string& s) {
    return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

Scene readText(const std::string& text, const StlOptions& options = {}) {
    return readStl(bytesOf(text), "test.stl", options);
}

// The unit cube, outward facing, two triangles per side, file normals correct.
std::vector<Facet> cubeFacets() {
    const glm::vec3 V[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    struct Side {
        int a, b, c, d;
        glm::vec3 n;
    };
    const Side sides[6] = {{0, 3, 2, 1, {0, 0, -1}}, {4, 5, 6, 7, {0, 0, 1}},
                           {0, 1, 5, 4, {0, -1, 0}}, {2, 3, 7, 6, {0, 1, 0}},
                           {1, 2, 6, 5, {1, 0, 0}},  {0, 4, 7, 3, {-1, 0, 0}}};
    std::vector<Facet> f;
    for (const Side& s : sides) {
        f.push_back({s.n, {V[s.a], V[s.b], V[s.c]}});
        f.push_back({s.n, {V[s.a], V[s.c], V[s.d]}});
    }
    return f;
}

std::string asciiStl(const std::vector<Facet>& facets, const std::string& name = "part") {
    std::ostringstream s;
    s.precision(9);
    s << "solid " << name << "\n";
    for (const Facet& f : facets) {
        s << "  facet normal " << f.normal.x << ' ' << f.normal.y << ' ' << f.normal.z << "\n";
        s << "    outer loop\n";
        for (const glm::vec3& v : f.v)
            s << "      vertex " << v.x << ' ' << v.y << ' ' << v.z << "\n";
        s << "    endloop\n  endfacet\n";
    }
    s << "endsolid " << name << "\n";
    return s.str();
}

std::string dataPath(const std::string& name) {
    return std::string(FACET_TEST_DATA_DIR) + "/stl/" + name;
}

const Mesh& onlyMesh(const Scene& scene) {
    EXPECT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.shapes.size(), 1u);
    checkMesh(scene.meshes.at(0));
    return scene.meshes.at(0);
}

// Expects readStl to throw LoadError with exactly this what().
void expectError(std::span<const std::byte> data, const std::string& expected,
                 const StlOptions& options = {}) {
    try {
        readStl(data, "test.stl", options);
        ADD_FAILURE() << "no LoadError; expected: " << expected;
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), expected);
        EXPECT_EQ(e.file(), "test.stl");
    }
}
void expectError(const std::string& text, const std::string& expected) {
    expectError(bytesOf(text), expected);
}

std::size_t distinctPositions(const Mesh& m) {
    std::set<std::tuple<float, float, float>> s;
    for (const glm::vec3& p : m.positions) s.insert({p.x, p.y, p.z});
    return s.size();
}

// ---------------------------------------------------------------------------------------------
// ASCII basics

TEST(StlAscii, SingleTriangleExactValues) {
    Scene scene = readText("solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                           "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n");
    const Mesh& m = onlyMesh(scene);
    EXPECT_EQ(scene.format, "stl-ascii");
    ASSERT_EQ(m.positions.size(), 3u);
    ASSERT_EQ(m.indices.size(), 3u);
    EXPECT_TRUE(m.colors.empty());
    EXPECT_TRUE(scene.warnings.empty());
    EXPECT_EQ(m.positions[m.indices[0]], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positions[m.indices[1]], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.positions[m.indices[2]], glm::vec3(0, 1, 0));
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
    EXPECT_EQ(scene.triangleCount(), 1u);
}

TEST(StlAscii, CubeWeldsTo8PositionsAnd24VerticesAtCrease60) {
    Scene scene = readText(asciiStl(cubeFacets()));
    const Mesh& m = onlyMesh(scene);
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(distinctPositions(m), 8u);
    // Every vertex normal is exactly one of the six axis directions.
    for (std::size_t t = 0; t < 12; ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(m.normals[m.indices[3 * t + k]], cubeFacets()[t].normal);
}

TEST(StlAscii, CreaseZeroGivesFlatFacets) {
    StlOptions flat;
    flat.creaseAngleDegrees = 0;
    const Mesh m = onlyMesh(readText(asciiStl(cubeFacets()), flat));
    EXPECT_EQ(m.positions.size(), 36u);
    for (std::uint32_t i = 0; i < 36; ++i) EXPECT_EQ(m.indices[i], i);
    for (std::size_t c = 0; c < 36; ++c) EXPECT_EQ(m.normals[c], cubeFacets()[c / 3].normal);
}

TEST(StlAscii, Crease180SmoothsTheCubeCorners) {
    StlOptions smooth;
    smooth.creaseAngleDegrees = 180;
    const Mesh m = onlyMesh(readText(asciiStl(cubeFacets()), smooth));
    ASSERT_EQ(m.positions.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        glm::vec3 expected = glm::normalize(m.positions[i] - glm::vec3(0.5f));
        EXPECT_NEAR(m.normals[i].x, expected.x, 1e-4f);
        EXPECT_NEAR(m.normals[i].y, expected.y, 1e-4f);
        EXPECT_NEAR(m.normals[i].z, expected.z, 1e-4f);
    }
}

TEST(StlAscii, Variants) {
    // Tabs, upper case, scientific notation, '+' signs, bare endsolid, no final newline.
    Scene scene = readText("SOLID\tX\n\tFACET NORMAL 0.0E+00 0.0e0 +1.0E+00\n\tOUTER LOOP\n"
                           "\t\tVERTEX 0 0 0\n\t\tVertex 1.0e+00 0 0\n\t\tvertex 0 1e0 -0\n"
                           "\tENDLOOP\n\tENDFACET\nENDSOLID");
    const Mesh& m = onlyMesh(scene);
    ASSERT_EQ(m.triangleCount(), 1u);
    EXPECT_EQ(m.positions[m.indices[1]], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
}

TEST(StlAscii, BomCrlfUpperCaseNonAsciiNameFromFile) {
    Scene scene = readStlFile(dataPath("cube_crlf_bom_upper_ascii.stl"));
    EXPECT_EQ(scene.format, "stl-ascii");
    EXPECT_EQ(onlyMesh(scene).triangleCount(), 12u);
    EXPECT_EQ(onlyMesh(scene).positions.size(), 24u);
}

TEST(StlAscii, SeveralSolidsAndEmptySolid) {
    Scene two = readStlFile(dataPath("two_solids_ascii.stl"));
    EXPECT_EQ(onlyMesh(two).triangleCount(), 4u);
    Scene empty = readText("solid empty\nendsolid empty\n");
    EXPECT_EQ(onlyMesh(empty).triangleCount(), 0u);
    EXPECT_TRUE(onlyMesh(empty).positions.empty());
    Scene withEmpty = readText(asciiStl({cubeFacets()[0]}) + "solid nothing\nendsolid\n");
    EXPECT_EQ(onlyMesh(withEmpty).triangleCount(), 1u);
}

TEST(StlAscii, LeadingWhitespaceAndQuotedName) {
    Scene scene = readText("  \r\n solid \"quoted name\" with spaces\r\nendsolid\r\n");
    EXPECT_EQ(scene.format, "stl-ascii");
}

TEST(StlAscii, SameResultTwice) {
    std::string text = asciiStl(cubeFacets());
    const Mesh a = onlyMesh(readText(text));
    const Mesh b = onlyMesh(readText(text));
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.indices, b.indices);
}

// ---------------------------------------------------------------------------------------------
// ASCII files of 1 MiB and more: parsed on two threads, the second from the first "facet" token
// after the middle (stl.cpp readAscii); results, warnings and errors as one thread gives them.

// A wavy sheet of 2 x 60 x 60 facets with shared corners (about 1.5 MB of text).
std::vector<Facet> sheetFacets() {
    auto at = [](int i, int j) {
        return glm::vec3(float(i) * 0.1f, float(j) * 0.1f,
                         float(std::sin(i * 0.3) * std::cos(j * 0.2)));
    };
    std::vector<Facet> f;
    for (int j = 0; j < 60; ++j)
        for (int i = 0; i < 60; ++i) {
            glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            for (auto [p, q, r] : {std::tuple{a, b, c}, std::tuple{a, c, d}})
                f.push_back({glm::normalize(glm::cross(q - p, r - p)), {p, q, r}});
        }
    return f;
}

// Solids of `perSolid` facets each, one after another.
std::string asciiSolids(const std::vector<Facet>& facets, std::size_t perSolid) {
    std::string text;
    for (std::size_t i = 0; i < facets.size(); i += perSolid) {
        std::vector<Facet> part(facets.begin() + std::ptrdiff_t(i),
                                facets.begin() +
                                    std::ptrdiff_t(std::min(facets.size(), i + perSolid)));
        text += asciiStl(part, std::to_string(i));
    }
    return text;
}

void expectSameMesh(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.indices, b.indices);
}

// 1-based line and column of a byte offset (lines end at '\n' here).
std::string placeOf(const std::string& text, std::size_t offset) {
    std::size_t lineStart = text.rfind('\n', offset - 1);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n');
    return std::to_string(line) + ":" + std::to_string(offset - lineStart + 1);
}

TEST(StlAsciiBig, SameMeshAsTheBinaryFileWhereverTheSolidsEnd) {
    const std::vector<Facet> facets = sheetFacets();
    const Scene binary = readStl(binaryStl("sheet", facets), "test.stl");
    for (std::size_t perSolid : {facets.size(), std::size_t(37), std::size_t(1)}) {
        const std::string text = asciiSolids(facets, perSolid);
        ASSERT_GT(text.size(), std::size_t(1) << 20);
        const Scene ascii = readText(text);
        EXPECT_TRUE(ascii.warnings.empty());
        expectSameMesh(onlyMesh(ascii), onlyMesh(binary));
    }
}

TEST(StlAsciiBig, FacetWordInANameLineWhereTheSecondThreadStarts) {
    // The solid name line "solid facet normal 0 0 1 outer loop ..." begins just after the split
    // point: the second thread's parse from the "facet" inside it is not the file's, and the
    // result is still the sequential one.
    const std::vector<Facet> facets = sheetFacets();
    const std::string nameLine =
        "solid facet normal 0 0 1 outer loop vertex 9 9 9 vertex 8 8 8 vertex 7 7 7 endloop "
        "endfacet\n";
    std::vector<Facet> first(facets.begin(), facets.begin() + 2600);
    std::string text = asciiStl(first);
    const std::size_t nameAt = text.size();
    text += nameLine;
    // Facets, then newlines, up to the size that puts the split 10 bytes before the name line.
    const std::size_t size = (nameAt - 10) * 2;
    std::vector<Facet> second;
    for (std::size_t n = 2600; n < facets.size(); ++n) {
        std::string one = asciiStl({facets[n]});
        one = one.substr(one.find('\n') + 1);
        one.resize(one.rfind("endsolid"));
        if (text.size() + one.size() + 16 > size) break;
        text += one;
        second.push_back(facets[n]);
    }
    text += "endsolid\n";
    text.resize(size, '\n');
    ASSERT_GE(text.size(), std::size_t(1) << 20);
    const std::size_t split = text.size() / 2;
    ASSERT_LE(split, nameAt + 6);
    ASSERT_GT(text.find(" facet", split), nameAt); // the first "facet" after it: the name's
    ASSERT_LT(text.find(" facet", split), nameAt + nameLine.size());
    std::vector<Facet> all = first;
    all.insert(all.end(), second.begin(), second.end());
    expectSameMesh(onlyMesh(readText(text)),
                   onlyMesh(readStl(binaryStl("sheet", all), "test.stl")));
}

TEST(StlAsciiBig, ErrorsInTheSecondHalfHaveTheirLineAndColumn) {
    const std::string text = asciiStl(sheetFacets());
    std::string misspelt = text;
    const std::size_t at = misspelt.rfind("endloop");
    misspelt[at + 5] = 'p'; // "endlop "
    misspelt[at + 6] = ' ';
    expectError(misspelt, "test.stl:" + placeOf(misspelt, at) +
                              ": error: expected 'endloop', found 'endlop'");
    std::string badNumber = text;
    const std::size_t vertexAt = badNumber.rfind("vertex ") + 7;
    badNumber[vertexAt] = 'x';
    expectError(badNumber,
                "test.stl:" + placeOf(badNumber, vertexAt) + ": error: expected a number, found '" +
                    badNumber.substr(vertexAt, badNumber.find(' ', vertexAt) - vertexAt) + "'");
    // An error in each half: the first one is reported.
    std::string both = misspelt;
    const std::size_t early = both.find("endloop");
    both[early + 5] = 'p';
    both[early + 6] = ' ';
    expectError(both,
                "test.stl:" + placeOf(both, early) + ": error: expected 'endloop', found 'endlop'");
}

TEST(StlAsciiBig, BadNormalsCountedInBothHalvesFirstPlaceKept) {
    std::vector<Facet> facets = sheetFacets();
    const std::string clean = asciiStl(facets);
    const Mesh expected = onlyMesh(readText(clean));
    // Only in the second half: that place; in both: the first half's place, all counted.
    std::string late = clean;
    const std::size_t lateAt = late.rfind("facet normal ") + 13;
    late = late.substr(0, lateAt) + "nan" + late.substr(late.find(' ', lateAt));
    Scene lateScene = readText(late);
    ASSERT_EQ(lateScene.warnings.size(), 1u);
    EXPECT_EQ(lateScene.warnings[0],
              "test.stl:" + placeOf(late, lateAt) +
                  ": warning: 1 facet normal(s) NaN or infinite: recomputed from the vertices");
    std::string both = late;
    const std::size_t earlyAt = both.find("facet normal ", 100) + 13;
    both = both.substr(0, earlyAt) + "inf" + both.substr(both.find(' ', earlyAt));
    Scene bothScene = readText(both);
    ASSERT_EQ(bothScene.warnings.size(), 1u);
    EXPECT_EQ(bothScene.warnings[0],
              "test.stl:" + placeOf(both, earlyAt) +
                  ": warning: 2 facet normal(s) NaN or infinite: recomputed from the vertices");
    EXPECT_EQ(onlyMesh(lateScene).indices, expected.indices);
}

// ---------------------------------------------------------------------------------------------
// Binary and detection

TEST(StlBinary, CubeAndFormat) {
    Scene scene = readStl(binaryStl("plain header", cubeFacets()), "cube.stl");
    EXPECT_EQ(scene.format, "stl-binary");
    const Mesh& m = onlyMesh(scene);
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_TRUE(m.colors.empty());
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(StlBinary, HeaderStartingWithSolidIsStillBinary) {
    Scene scene = readStlFile(dataPath("cube_solid_header_binary.stl"));
    EXPECT_EQ(scene.format, "stl-binary");
    EXPECT_EQ(onlyMesh(scene).triangleCount(), 12u);
    // Also with a "solid" header and a NUL-free count (exact size decides, next token not facet).
    auto bytes = binaryStl("solid x\nnot a facet", cubeFacets());
    EXPECT_EQ(readStl(bytes, "t.stl").format, "stl-binary");
}

TEST(StlBinary, TrailingBytesAreIgnoredWithAWarning) {
    Scene scene = readStlFile(dataPath("cube_trailing_bytes_binary.stl"));
    EXPECT_EQ(scene.format, "stl-binary");
    EXPECT_EQ(onlyMesh(scene).triangleCount(), 12u);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_EQ(scene.warnings[0], dataPath("cube_trailing_bytes_binary.stl") +
                                     ": byte 684: warning: 7 byte(s) after the last facet ignored");
}

TEST(StlBinary, ZeroFacetsIsAnEmptyMesh) {
    Scene scene = readStlFile(dataPath("empty_binary.stl"));
    EXPECT_EQ(scene.format, "stl-binary");
    EXPECT_EQ(onlyMesh(scene).triangleCount(), 0u);
    EXPECT_EQ(scene.triangleCount(), 0u);
}

TEST(StlBinary, NegativeZeroWeldsWithZero) {
    std::vector<Facet> f = {{{0, 0, 1}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                            {{0, 0, 1}, {{1, 0, 0}, {1, 1, 0}, {-0.0f, 1, -0.0f}}}};
    const Mesh m = onlyMesh(readStl(binaryStl("", f), "t.stl"));
    EXPECT_EQ(m.positions.size(), 4u);
}

// ---------------------------------------------------------------------------------------------
// Normals

TEST(StlNormals, FileNormalUsedOnlyWhenItAgreesWithTheWinding) {
    StlOptions flat;
    flat.creaseAngleDegrees = 0;
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    // Agrees, tilted and not unit: used, normalised.
    glm::vec3 tilted(0, 3, 4);
    const Mesh m1 = onlyMesh(readStl(binaryStl("", {{tilted, {a, b, c}}}), "t", flat));
    EXPECT_EQ(m1.normals[0], glm::vec3(0, 0.6f, 0.8f));
    // Flipped: recomputed from the vertex order.
    const Mesh m2 = onlyMesh(readStl(binaryStl("", {{{0, 0, -1}, {a, b, c}}}), "t", flat));
    EXPECT_EQ(m2.normals[0], glm::vec3(0, 0, 1));
    // Zero: recomputed.
    const Mesh m3 = onlyMesh(readStl(binaryStl("", {{{0, 0, 0}, {a, b, c}}}), "t", flat));
    EXPECT_EQ(m3.normals[0], glm::vec3(0, 0, 1));
    // Perpendicular to the true normal (dot 0): recomputed.
    const Mesh m4 = onlyMesh(readStl(binaryStl("", {{{1, 0, 0}, {a, b, c}}}), "t", flat));
    EXPECT_EQ(m4.normals[0], glm::vec3(0, 0, 1));
}

TEST(StlNormals, WrongFileNormalDoesNotChangeCreases) {
    // The cube with every file normal flipped: same 24 vertices, outward normals.
    auto facets = cubeFacets();
    for (Facet& f : facets) f.normal = -f.normal;
    const Mesh m = onlyMesh(readStl(binaryStl("", facets), "t"));
    EXPECT_EQ(m.positions.size(), 24u);
    for (std::size_t t = 0; t < 12; ++t)
        EXPECT_EQ(m.normals[m.indices[3 * t]], cubeFacets()[t].normal);
}

TEST(StlNormals, NanFileNormalIsAWarningAndRecomputed) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto bytes = binaryStl("", {{{nan, 0, 0}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}});
    Scene scene = readStl(bytes, "t.stl");
    EXPECT_EQ(onlyMesh(scene).normals[0], glm::vec3(0, 0, 1));
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_EQ(
        scene.warnings[0],
        "t.stl: byte 84: warning: 1 facet normal(s) NaN or infinite: recomputed from the vertices");
    Scene ascii = readText("solid\nfacet normal nan inf 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                           "vertex 0 1 0\nendloop\nendfacet\nendsolid\n");
    EXPECT_EQ(onlyMesh(ascii).normals[0], glm::vec3(0, 0, 1));
    ASSERT_EQ(ascii.warnings.size(), 1u);
    EXPECT_EQ(ascii.warnings[0], "test.stl:2:14: warning: 1 facet normal(s) NaN or infinite: "
                                 "recomputed from the vertices");
}

TEST(StlNormals, DegenerateTrianglesAreKeptWithUnitNormals) {
    std::vector<Facet> f = {{{0, 0, 0}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}},  // collinear
                            {{0, 0, 0}, {{5, 5, 5}, {5, 5, 5}, {5, 5, 5}}},  // a point
                            {{0, 1, 0}, {{0, 0, 0}, {0, 0, 0}, {3, 0, 0}}},  // file normal kept
                            {{0, 0, 1}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}}; // a real one
    for (float crease : {0.0f, 60.0f, 180.0f}) {
        StlOptions o;
        o.creaseAngleDegrees = crease;
        const Mesh m = onlyMesh(readStl(binaryStl("", f), "t", o));
        EXPECT_EQ(m.triangleCount(), 4u);
        for (const glm::vec3& n : m.normals) {
            EXPECT_FALSE(std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z));
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        }
        EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0, 0, 1));
        EXPECT_EQ(m.normals[m.indices[6]], glm::vec3(0, 1, 0));
        EXPECT_EQ(m.normals[m.indices[9]], glm::vec3(0, 0, 1));
    }
}

// A closed cylinder: n segments, radius 1, height 2, caps as fans around a centre.
std::vector<Facet> cylinder(int n) {
    std::vector<Facet> f;
    auto rim = [&](int i, float z) {
        double a = 2 * std::numbers::pi * (i % n) / n;
        return glm::vec3(float(std::cos(a)), float(std::sin(a)), z);
    };
    for (int i = 0; i < n; ++i) {
        glm::vec3 b0 = rim(i, 0), b1 = rim(i + 1, 0), t0 = rim(i, 2), t1 = rim(i + 1, 2);
        f.push_back({{0, 0, 0}, {b0, b1, t1}});
        f.push_back({{0, 0, 0}, {b0, t1, t0}});
        f.push_back({{0, 0, 1}, {glm::vec3(0, 0, 2), t0, t1}});
        f.push_back({{0, 0, -1}, {glm::vec3(0, 0, 0), b1, b0}});
    }
    return f;
}

TEST(StlNormals, CylinderSideIsSmoothAndCapEdgesSharp) {
    const int n = 64;
    const Mesh m = onlyMesh(readStl(binaryStl("", cylinder(n)), "cyl.stl"));
    EXPECT_EQ(m.triangleCount(), std::size_t(4 * n));
    // One side vertex and one cap vertex per rim position, plus the two cap centres.
    EXPECT_EQ(m.positions.size(), std::size_t(4 * n + 2));
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 p = m.positions[i], nn = m.normals[i];
        if (std::fabs(nn.z) > 0.5f) {
            EXPECT_EQ(nn, glm::vec3(0, 0, p.z > 1 ? 1.0f : -1.0f)) << i;
        } else {
            // Side: radial, the same for both triangles of each quad (angle weighting).
            EXPECT_NEAR(nn.x, p.x, 2e-4f) << i;
            EXPECT_NEAR(nn.y, p.y, 2e-4f) << i;
            EXPECT_EQ(nn.z, 0.0f) << i;
        }
    }
}

TEST(StlNormals, LargeFanAroundOneVertex) {
    // A flat disk of 40 triangles: one centre vertex (the >16 corner path) with normal +z.
    std::vector<Facet> f;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
        double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * ((i + 1) % n) / n;
        f.push_back({{0, 0, 1},
                     {glm::vec3(0), glm::vec3(float(std::cos(a0)), float(std::sin(a0)), 0),
                      glm::vec3(float(std::cos(a1)), float(std::sin(a1)), 0)}});
    }
    const Mesh m = onlyMesh(readStl(binaryStl("", f), "disk.stl"));
    EXPECT_EQ(m.positions.size(), std::size_t(n + 1));
    for (const glm::vec3& nn : m.normals) EXPECT_EQ(nn, glm::vec3(0, 0, 1));
}

// ---------------------------------------------------------------------------------------------
// Colours

std::set<std::tuple<int, int, int, int>> colorSet(const Mesh& m) {
    std::set<std::tuple<int, int, int, int>> s;
    for (auto c : m.colors) s.insert({c.r, c.g, c.b, c.a});
    return s;
}

glm::u8vec4 triangleColor(const Mesh& m, std::size_t t) {
    return m.colors.at(m.indices.at(3 * t));
}

TEST(StlColor, VisCamBitLayoutAndNeutralForUncolouredFacets) {
    Scene scene = readStlFile(dataPath("cube_viscam_binary.stl"));
    const Mesh& m = onlyMesh(scene);
    ASSERT_EQ(m.colors.size(), m.positions.size());
    // Facets 0-1: bit 15 + red 31 (bits 10-14); 2-3: bit 15 + blue 31 (bits 0-4); rest: none.
    EXPECT_EQ(triangleColor(m, 0), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(triangleColor(m, 1), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(triangleColor(m, 2), glm::u8vec4(0, 0, 255, 255));
    EXPECT_EQ(triangleColor(m, 5), glm::u8vec4(204, 204, 204, 255));
    EXPECT_EQ(m.positions.size(), 24u); // colours change per side only: no extra split
    // Off: no colours.
    StlOptions off;
    off.colorMode = StlColorMode::Off;
    EXPECT_TRUE(onlyMesh(readStlFile(dataPath("cube_viscam_binary.stl"), off)).colors.empty());
}

TEST(StlColor, MagicsHeaderColourMaterialAndInvertedBit) {
    Scene scene = readStlFile(dataPath("cube_magics_binary.stl"));
    const Mesh& m = onlyMesh(scene);
    ASSERT_EQ(m.colors.size(), m.positions.size());
    // Facets 0-1: bit 15 clear, red 31 in bits 0-4; others bit 15 set: the part colour, which
    // is the MATERIAL= diffuse (preferred over COLOR=).
    EXPECT_EQ(triangleColor(m, 0), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(triangleColor(m, 4), glm::u8vec4(0x80, 0x80, 0x80, 0xff));
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec4(128 / 255.0f, 128 / 255.0f, 128 / 255.0f, 1));
    EXPECT_EQ(scene.materials[0].specular, glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(scene.materials[0].ambient, glm::vec4(32 / 255.0f, 32 / 255.0f, 32 / 255.0f, 1));
    EXPECT_EQ(scene.shapes[0].material, std::optional<std::uint32_t>(0));
}

TEST(StlColor, MagicsColourWithoutMaterial) {
    auto facets = cubeFacets();
    facets[0].attribute = 0x7C00; // bit 15 clear: own colour, blue 31 in bits 10-14
    for (std::size_t i = 1; i < facets.size(); ++i) facets[i].attribute = 0x8000;
    std::string header = "x COLOR=";
    header += std::string("\x10\x20\x30\x40", 4);
    Scene scene = readStl(binaryStl(header, facets), "t.stl");
    const Mesh& m = onlyMesh(scene);
    EXPECT_EQ(triangleColor(m, 0), glm::u8vec4(0, 0, 255, 255));
    EXPECT_EQ(triangleColor(m, 1), glm::u8vec4(0x10, 0x20, 0x30, 0x40));
    EXPECT_TRUE(scene.materials.empty());
    EXPECT_FALSE(scene.shapes[0].material.has_value());
    // Forcing VisCAM reads the same words the other way round.
    StlOptions viscam;
    viscam.colorMode = StlColorMode::VisCam;
    const Mesh v = onlyMesh(readStl(binaryStl(header, facets), "t.stl", viscam));
    EXPECT_EQ(triangleColor(v, 0), glm::u8vec4(204, 204, 204, 255));
    EXPECT_EQ(triangleColor(v, 1), glm::u8vec4(0, 0, 0, 255));
}

TEST(StlColor, AttributeWithoutBit15IsNoColourInAuto) {
    auto facets = cubeFacets();
    for (Facet& f : facets) f.attribute = 0x2020;
    EXPECT_TRUE(onlyMesh(readStl(binaryStl("", facets), "t")).colors.empty());
    StlOptions viscam;
    viscam.colorMode = StlColorMode::VisCam;
    EXPECT_TRUE(onlyMesh(readStl(binaryStl("", facets), "t", viscam)).colors.empty());
    // Forced Magics reads 0x2020 as own colour: R 0, G 1, B 8 -> (0, 8, 66).
    StlOptions magics;
    magics.colorMode = StlColorMode::Magics;
    const Mesh m = onlyMesh(readStl(binaryStl("", facets), "t", magics));
    EXPECT_EQ(colorSet(m), (std::set<std::tuple<int, int, int, int>>{{0, 8, 66, 255}}));
}

TEST(StlColor, DifferentColoursSplitSharedVertices) {
    // Two coplanar triangles sharing an edge: 4 vertices, or 6 when their colours differ.
    std::vector<Facet> f = {{{0, 0, 1}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 0x8000 | 31},
                            {{0, 0, 1}, {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 0x8000 | 31}};
    EXPECT_EQ(onlyMesh(readStl(binaryStl("", f), "t")).positions.size(), 4u);
    f[1].attribute = 0x8000 | (31 << 10);
    const Mesh m = onlyMesh(readStl(binaryStl("", f), "t"));
    EXPECT_EQ(m.positions.size(), 6u);
    EXPECT_EQ(distinctPositions(m), 4u);
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(StlColor, AsciiHasNoColour) {
    EXPECT_TRUE(onlyMesh(readText(asciiStl(cubeFacets()))).colors.empty());
}

// ---------------------------------------------------------------------------------------------
// Errors: every path, with the exact place

TEST(StlErrors, EmptyFile) {
    expectError(std::span<const std::byte>(), "test.stl: byte 0: error: empty file (0 bytes)");
}

TEST(StlErrors, NeitherAsciiNorBinary) {
    expectError("hello world",
                "test.stl: byte 0: error: not an STL file: not ASCII STL (no 'solid' followed by "
                "text at the start) and too short for binary STL (11 bytes, the header alone is "
                "84)");
    std::string text(200, 'x');
    expectError(text, "test.stl: byte 80: error: binary STL facet count 2021161080 needs "
                      "101058054084 bytes but the file has 200 (truncated, or not an STL file)");
}

TEST(StlErrors, TruncatedBinary) {
    auto bytes = binaryStl("", cubeFacets());
    bytes.resize(bytes.size() - 1);
    expectError(bytes, "test.stl: byte 80: error: binary STL facet count 12 needs 684 bytes but "
                       "the file has 683 (truncated, or not an STL file)");
    // A header only.
    bytes.resize(84);
    expectError(bytes, "test.stl: byte 80: error: binary STL facet count 12 needs 684 bytes but "
                       "the file has 84 (truncated, or not an STL file)");
    // Shorter than the header, starting with "solid" but with a NUL: not read as ASCII.
    std::string s("solid x\0\0", 9);
    expectError(s, "test.stl: byte 0: error: not an STL file: not ASCII STL (no 'solid' followed "
                   "by text at the start) and too short for binary STL (9 bytes, the header "
                   "alone is 84)");
}

TEST(StlErrors, CountLargerThanTheFileAllowsAllocatesNothing) {
    auto bytes = binaryStl("solid big", cubeFacets(), 0xFFFFFFFF);
    expectError(bytes, "test.stl: byte 80: error: binary STL facet count 4294967295 needs "
                       "214748364834 bytes but the file has 684 (truncated, or not an STL file)");
}

TEST(StlErrors, BinaryNanAndInfiniteCoordinates) {
    auto facets = cubeFacets();
    facets[2].v[1].y = std::numeric_limits<float>::quiet_NaN();
    // Facet 2 starts at 84 + 100; vertex 2 y is float 7 of the facet: + 28.
    expectError(binaryStl("", facets),
                "test.stl: byte 212: error: facet 2: vertex coordinate is NaN or infinite");
    facets = cubeFacets();
    facets[11].v[2].z = -std::numeric_limits<float>::infinity();
    expectError(binaryStl("", facets),
                "test.stl: byte 678: error: facet 11: vertex coordinate is NaN or infinite");
}

const std::string kTriangle = "solid t\n"            // line 1
                              "facet normal 0 0 1\n" // 2
                              " outer loop\n"        // 3
                              "  vertex 0 0 0\n"     // 4
                              "  vertex 1 0 0\n"     // 5
                              "  vertex 0 1 0\n"     // 6
                              " endloop\n"           // 7
                              "endfacet\n"           // 8
                              "endsolid t\n";        // 9

// kTriangle with the first `from` replaced by `to` must fail to read with `expected`.
void expectErrorReplacing(const std::string& from, const std::string& to,
                          const std::string& expected) {
    std::string text = kTriangle;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "'" << from << "' is not in kTriangle";
    expectError(text.replace(at, from.size(), to), expected);
}

TEST(StlErrors, AsciiMissingKeywords) {
    expectErrorReplacing("  vertex 1 0 0", "  vortex 1 0 0",
                         "test.stl:5:3: error: expected 'vertex', found 'vortex'");
    expectErrorReplacing(" outer loop", " outer",
                         "test.stl:4:3: error: expected 'loop', found 'vertex'");
    expectErrorReplacing("facet normal", "facet",
                         "test.stl:2:7: error: expected 'normal', found '0'");
    expectErrorReplacing(" endloop", "  vertex 1 1 1\n endloop",
                         "test.stl:7:3: error: expected 'endloop', found 'vertex'");
    expectErrorReplacing("endfacet\n", "",
                         "test.stl:8:1: error: expected 'endfacet', found 'endsolid'");
    expectErrorReplacing("facet normal", "facets normal",
                         "test.stl:2:1: error: expected 'facet' or 'endsolid', found 'facets'");
    expectError(
        "solid t\n" + std::string(30, 'z'),
        "test.stl:2:1: error: expected 'facet' or 'endsolid', found 'zzzzzzzzzzzzzzzzzzzzzzzz'");
}

TEST(StlErrors, AsciiTruncated) {
    expectError(kTriangle.substr(0, kTriangle.find("  vertex 0 1 0")),
                "test.stl:6:1: error: expected 'vertex', found end of file");
    expectError(kTriangle.substr(0, kTriangle.find("endsolid")),
                "test.stl:9:1: error: expected 'facet' or 'endsolid', found end of file");
    expectError(kTriangle.substr(0, kTriangle.find("0 1 0\n") + 2),
                "test.stl:6:12: error: expected a number, found end of file");
    expectError("solid", "test.stl:1:6: error: expected 'facet' or 'endsolid', found end of file");
    expectError("solid t\r\nfacet normal 0 0 1\r\n outer loop\r\n  vertex 0 0",
                "test.stl:4:13: error: expected a number, found end of file");
}

TEST(StlErrors, AsciiBadNumbers) {
    expectErrorReplacing("vertex 1 0 0", "vertex 1 abc 0",
                         "test.stl:5:12: error: expected a number, found 'abc'");
    expectErrorReplacing("vertex 1 0 0", "vertex 1 0x5 0",
                         "test.stl:5:12: error: expected a number, found '0x5'");
    expectErrorReplacing("vertex 1 0 0", "vertex 1,0 0 0",
                         "test.stl:5:10: error: expected a number, found '1,0'");
    expectErrorReplacing("vertex 1 0 0", "vertex 1 nan 0",
                         "test.stl:5:12: error: vertex coordinate is NaN or infinite");
    expectErrorReplacing("vertex 0 1 0", "vertex 0 1 -inf",
                         "test.stl:6:14: error: vertex coordinate is NaN or infinite");
    expectErrorReplacing("vertex 0 1 0", "vertex 1e39 1 0",
                         "test.stl:6:10: error: vertex coordinate is NaN or infinite");
}

TEST(StlErrors, AsciiGarbageAfterEndsolid) {
    expectError(kTriangle + "junk\n",
                "test.stl:10:1: error: expected 'solid' or end of file, found 'junk'");
}

TEST(StlErrors, ColumnsCountBytesAfterBomAndLoneCr) {
    // The BOM is 3 bytes of line 1; a lone CR ends a line (classic Mac OS).
    expectError("\xEF\xBB\xBFsolid t\rfacet normal 0 0 1\router lop\r",
                "test.stl:3:7: error: expected 'loop', found 'lop'");
}

TEST(StlErrors, MissingFile) {
    const std::string path = dataPath("does_not_exist.stl");
    try {
        readStlFile(path);
        ADD_FAILURE() << "no LoadError";
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": error: cannot open: No such file or directory");
    }
}

// ---------------------------------------------------------------------------------------------
// Output pinned bit for bit
//
// A generated model that exercises every path of welding and smoothing: a fine torus (over
// 100k triangles: the two-thread path), a coarse faceted torus (creases at 60 degrees), a UV
// sphere (64-corner fans at the poles), degenerate and flipped triangles, -0 coordinates, and
// file normals that are exact, unnormalised, reversed, zero, NaN or random. The checksums
// were taken before the loader was optimised; any change in vertex order, normal bits or
// indices changes them.

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
    return h;
}

template <class T>
std::uint64_t fnv1a(std::uint64_t h, const std::vector<T>& v) {
    std::uint64_t n = v.size();
    h = fnv1a(h, &n, sizeof n);
    return fnv1a(h, v.data(), v.size() * sizeof(T));
}

std::uint64_t meshChecksum(const Mesh& m) {
    std::uint64_t h = 0xCBF29CE484222325ull;
    h = fnv1a(h, m.positions);
    h = fnv1a(h, m.normals);
    h = fnv1a(h, m.colors);
    return fnv1a(h, m.indices);
}

std::vector<Facet> checksumModel(bool fine) {
    std::uint32_t rng = 12345;
    auto next = [&] {
        rng = rng * 1664525u + 1013904223u;
        return rng >> 8; // 24 bits
    };
    std::vector<Facet> facets;
    auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        Facet f{glm::vec3(0), {a, b, c}};
        if (next() % 16 == 0) std::swap(f.v[1], f.v[2]); // flipped winding
        glm::vec3 n = glm::cross(f.v[1] - f.v[0], f.v[2] - f.v[0]);
        float len = glm::length(n);
        if (len > 0) n /= len;
        switch (next() % 10) {
        case 0:
            f.normal = 2.5f * n;
            break; // unnormalised, agrees
        case 1:
            f.normal = -n;
            break; // reversed
        case 2:
            f.normal = glm::vec3(0);
            break; // none
        case 3:
            f.normal = glm::vec3(std::nanf(""), 0, 0);
            break;
        case 4: {
            // Drawn z, y, x one statement each: the order of a call's arguments is unspecified
            // (GCC evaluates them right to left, clang left to right), and the pinned checksums
            // below are of this order.
            const float z = float(next()) - 8e6f;
            const float y = float(next()) - 8e6f;
            const float x = float(next()) - 8e6f;
            f.normal = glm::vec3(x, y, z);
            break;
        }
        default:
            f.normal = n;
            break;
        }
        f.attribute = std::uint16_t(next() & 0xFFFF);
        facets.push_back(f);
    };
    auto torusAt = [](int i, int j, int ring, int tube, double R, double a) {
        double u = 2 * std::numbers::pi * (i % ring) / ring;
        double v = 2 * std::numbers::pi * (j % tube) / tube;
        return glm::vec3(float((R + a * std::cos(v)) * std::cos(u)),
                         float((R + a * std::cos(v)) * std::sin(u)), float(a * std::sin(v)));
    };
    auto torus = [&](int ring, int tube, double R, double a, glm::vec3 offset) {
        for (int i = 0; i < ring; ++i)
            for (int j = 0; j < tube; ++j) {
                glm::vec3 p00 = torusAt(i, j, ring, tube, R, a) + offset;
                glm::vec3 p10 = torusAt(i + 1, j, ring, tube, R, a) + offset;
                glm::vec3 p11 = torusAt(i + 1, j + 1, ring, tube, R, a) + offset;
                glm::vec3 p01 = torusAt(i, j + 1, ring, tube, R, a) + offset;
                add(p00, p10, p11);
                add(p00, p11, p01);
            }
    };
    if (fine) torus(300, 200, 10, 3, glm::vec3(0)); // 120000 triangles
    torus(9, 5, 4, 1.5, glm::vec3(30, 0, 0));       // faceted: creases
    // UV sphere around the origin (so some coordinates are exactly 0, some -0).
    const int segments = 64, rings = 24;
    auto sphereAt = [&](int ring, int segment) {
        double theta = std::numbers::pi * ring / rings;
        double phi = 2 * std::numbers::pi * (segment % segments) / segments;
        return glm::vec3(float(std::sin(theta) * std::cos(phi)),
                         float(std::sin(theta) * std::sin(phi)), float(std::cos(theta))) *
               5.0f;
    };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            glm::vec3 a = sphereAt(r, s), b = sphereAt(r + 1, s), c = sphereAt(r + 1, s + 1),
                      d = sphereAt(r, s + 1);
            if (r != rings - 1) add(a, b, c);
            if (r != 0) add(a, c, d);
        }
    // Degenerate triangles: repeated and collinear corners, touching the sphere.
    for (int i = 0; i < 20; ++i) {
        glm::vec3 a = sphereAt(i % rings, i), b = sphereAt(i % rings + 1, i);
        add(a, a, b);
        add(a, 0.5f * (a + b), b);
    }
    add(glm::vec3(-0.0f, 0.0f, 5.0f), glm::vec3(1, 0, 5), glm::vec3(0, -0.0f, 6));
    return facets;
}

TEST(StlChecksum, GeneratedModelIsPinnedBitForBit) {
    const std::vector<Facet> fine = checksumModel(true);
    std::vector<Facet> plain = fine;
    for (Facet& f : plain) f.attribute = 0;
    const std::vector<std::byte> plainBytes = binaryStl("checksum", plain);
    const std::vector<std::byte> colourBytes = binaryStl("checksum", fine); // VisCAM bits
    struct Case {
        const std::vector<std::byte>* bytes;
        float crease;
        std::uint64_t expected;
    };
    const Case cases[] = {
        {&plainBytes, 60.0f, 4175851632753278657ull},
        {&plainBytes, 0.0f, 15725721477986151957ull},
        {&plainBytes, 180.0f, 13710168199517561140ull},
        {&plainBytes, 30.0f, 9792453483483309513ull},
        {&colourBytes, 60.0f, 1368173646441816739ull},
    };
    for (const Case& c : cases) {
        StlOptions options;
        options.creaseAngleDegrees = c.crease;
        const Scene scene = readStl(*c.bytes, "checksum.stl", options);
        EXPECT_EQ(meshChecksum(onlyMesh(scene)), c.expected)
            << "crease " << c.crease << (c.bytes == &colourBytes ? " colour" : "");
    }
    // ASCII: the small part only (the file normals print with 9 digits: exact round trip).
    const std::vector<Facet> coarse = checksumModel(false);
    const std::uint64_t asciiExpected = 15635975551536862575ull;
    EXPECT_EQ(meshChecksum(onlyMesh(readText(asciiStl(coarse)))), asciiExpected);
}

TEST(LoadErrorFormat, TextBinaryAndNoPlace) {
    EXPECT_STREQ(LoadError("a.stl", SourcePlace{3, 14, std::nullopt}, "bad").what(),
                 "a.stl:3:14: error: bad");
    EXPECT_STREQ(LoadError("a.stl", SourcePlace{3, std::nullopt, std::nullopt}, "bad").what(),
                 "a.stl:3: error: bad");
    EXPECT_STREQ(LoadError("b.stl", SourcePlace{std::nullopt, std::nullopt, 80}, "bad").what(),
                 "b.stl: byte 80: error: bad");
    LoadError e("c.wrl", SourcePlace{}, "gone");
    EXPECT_STREQ(e.what(), "c.wrl: error: gone");
    EXPECT_EQ(e.message(), "gone");
    EXPECT_EQ(e.file(), "c.wrl");
    EXPECT_FALSE(e.place().line.has_value());
}

} // namespace
} // namespace facet
