// Tests of formats/model_usage.h (bytes the display needs) and the parser's value byte ranges
// (formats/vrml/vrml_parser.h Value::begin/end) it is built on.
#include "formats/load_error.h"
#include "formats/model_file.h"
#include "formats/model_usage.h"
#include "formats/stl/stl_writer.h"
#include "formats/vrml/vrml_parser.h"

#include <gtest/gtest.h>
#include <zlib.h>

namespace facet {
namespace {

std::span<const std::byte> bytesOf(const std::string& s) {
    return std::as_bytes(std::span(s.data(), s.size()));
}

ModelUsage usageOf(const std::string& text) {
    Scene scene = readModel(bytesOf(text), "u.wrl");
    return measureModelUsage(bytesOf(text), "u.wrl", ModelOptions{}, scene);
}

TEST(ParserByteRanges, ValuesKnowWhereTheirTextIs) {
    std::string text = "#VRML V2.0 utf8\nTransform { translation 1 2 3 children [ Shape { } ] }";
    std::vector<std::string> warnings;
    vrml::Parsed p = vrml::parse(text, "r.wrl", warnings);
    ASSERT_EQ(p.roots.size(), 1u);
    const vrml::Value* t = p.roots[0]->find("translation");
    ASSERT_TRUE(t);
    EXPECT_EQ(text.substr(t->begin, t->end - t->begin), "1 2 3");
    const vrml::Value* c = p.roots[0]->find("children");
    ASSERT_TRUE(c);
    EXPECT_EQ(text.substr(c->begin, c->end - c->begin), "[ Shape { } ]");
    std::string quoted = "#VRML V2.0 utf8\nWorldInfo { title \"a \\\"b\\\"\" }";
    vrml::Parsed q = vrml::parse(quoted, "q.wrl", warnings);
    const vrml::Value* title = q.roots[0]->find("title");
    EXPECT_EQ(quoted.substr(title->begin, title->end - title->begin), "\"a \\\"b\\\"\"");
}

// ParseLimits::maxNumbersPerValue (what measureModelUsage parses with): values keep their
// first numbers and their byte ranges; the numbers after the cap are still checked.
TEST(ParserByteRanges, NumbersPastTheCapAreReadButNotStored) {
    std::string text = "#VRML V2.0 utf8\nCoordinate { point [ 1 2 3, 4 5 6, 7 8 9 ] }\n"
                       "Switch { whichChoice 2 }";
    std::vector<std::string> warnings;
    vrml::ParseLimits limits;
    limits.maxNumbersPerValue = 2;
    vrml::Parsed p = vrml::parse(text, "c.wrl", warnings, limits);
    ASSERT_EQ(p.roots.size(), 2u);
    const vrml::Value* point = p.roots[0]->find("point");
    ASSERT_TRUE(point);
    EXPECT_EQ(point->numbers, (std::vector<double>{1, 2}));
    EXPECT_EQ(text.substr(point->begin, point->end - point->begin), "[ 1 2 3, 4 5 6, 7 8 9 ]");
    EXPECT_EQ(p.roots[1]->find("whichChoice")->numbers, (std::vector<double>{2}));
    std::string bad = "#VRML V2.0 utf8\nCoordinate { point [ 1 2 3, 4 5 6,\n 7 8e 9 ] }";
    try {
        vrml::parse(bad, "c.wrl", warnings, limits);
        ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
        EXPECT_STREQ(e.what(), "c.wrl:3:4: error: expected a number, got '8e'");
    }
}

TEST(ModelUsage, VrmlCountsUsedFieldValuesOnly) {
    // Needed: header (15), "1 0 0" (5), "[ 0 0 0, 1 0 0, 0 1 0 ]" (23), "[ 0 1 2 ]" (9).
    std::string text =
        "#VRML V2.0 utf8\n"
        "# comment\n"
        "WorldInfo { title \"x\" }\n"
        "Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
        "  geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }"
        " coordIndex [ 0 1 2 ] } }\n"
        "Switch { choice [ Shape { geometry Box { size 5 5 5 } } ] }\n";
    ModelUsage u = usageOf(text);
    EXPECT_FALSE(u.gzip);
    EXPECT_EQ(u.header, "#VRML V2.0 utf8");
    EXPECT_EQ(u.measuredBytes, text.size());
    EXPECT_EQ(u.neededBytes, 15u + 5 + 23 + 9);
    EXPECT_EQ(u.unneededBytes(), text.size() - 52);
    EXPECT_EQ(u.textures, 0u);
}

TEST(ModelUsage, UseCountsOnceAndTexturesAreCounted) {
    std::string text =
        "#VRML V2.0 utf8\n"
        "DEF S Shape { appearance Appearance { texture ImageTexture { url \"a.png\" } }"
        " geometry Sphere { radius 2 } }\n"
        "Transform { translation 1 1 1 children USE S }\n";
    ModelUsage u = usageOf(text);
    EXPECT_EQ(u.neededBytes, 15u + 1 + 5 + 7); // header, "2", "1 1 1", "\"a.png\""
    EXPECT_EQ(u.textures, 1u);
}

TEST(ModelUsage, ExtrusionBillboardAndEveryLodLevelAreNeeded) {
    std::string text = "#VRML V2.0 utf8\n"
                       "LOD { range [ 5 ] center 0 0 0 level [\n"
                       "  Shape { geometry Sphere { radius 2 } }\n"
                       "  Billboard { axisOfRotation 0 0 0 children Shape { geometry Extrusion {"
                       " spine [ 0 0 0, 0 1 0 ] endCap FALSE } } }\n"
                       "] }\n";
    ModelUsage u = usageOf(text);
    // header 15, "[ 5 ]" 5, "0 0 0" 5, "2" 1, "0 0 0" 5, "[ 0 0 0, 0 1 0 ]" 16, "FALSE" 5.
    EXPECT_EQ(u.neededBytes, 15u + 5 + 5 + 1 + 5 + 16 + 5);
    std::string v1 = "#VRML V1.0 ascii\nLOD { range [ 5 ] Sphere { radius 2 } Cube { width 3 } }\n";
    // header 16, "[ 5 ]" 5, "2" 1, "3" 1.
    EXPECT_EQ(usageOf(v1).neededBytes, 16u + 5 + 1 + 1);
}

TEST(ModelUsage, TexCoordsCountOnlyForTexturedShapes) {
    const std::string faceSet = "geometry IndexedFaceSet { coordIndex [ 0 1 2 ] "
                                "texCoord TextureCoordinate { point [ 0 0 ] } texCoordIndex [ 0 ] "
                                "coord Coordinate { point [ 0 0 0 ] } } }\n";
    // Untextured: coordIndex [ 0 1 2 ] (9) and point [ 0 0 0 ] (9); texCoord not read.
    ModelUsage plain = usageOf("#VRML V2.0 utf8\nShape { " + faceSet);
    EXPECT_EQ(plain.neededBytes, 15u + 9 + 9);
    // Textured: also image "1 1 1 0" (7), scale "2 2" (3), texCoord point (7), index (5).
    ModelUsage textured = usageOf(
        "#VRML V2.0 utf8\nShape { appearance Appearance { texture PixelTexture { image 1 1 1 0 } "
        "textureTransform TextureTransform { scale 2 2 } } " +
        faceSet);
    EXPECT_EQ(textured.neededBytes, 15u + 9 + 9 + 7 + 3 + 7 + 5);
    EXPECT_EQ(textured.textures, 1u);
    ModelUsage v1 = usageOf("#VRML V1.0 ascii\nTexture2 { filename \"a.png\" wrapS CLAMP }\n"
                            "Texture2Transform { scaleFactor 2 2 }\n"
                            "TextureCoordinate2 { point [ 0 0 ] }\n");
    EXPECT_EQ(v1.neededBytes, 16u + 7 + 5 + 3 + 7);
    EXPECT_EQ(v1.textures, 1u);
}

TEST(ModelUsage, Vrml1PropertiesAndGzipMeasureTheInflatedText) {
    std::string text = "#VRML V1.0 ascii\n"
                       "Separator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                       "  IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } Info { string \"x\" } }\n";
    ModelUsage plain = usageOf(text);
    EXPECT_EQ(plain.neededBytes,
              16u + 23 + 15); // header, point [...], coordIndex [...]

    uLongf size = compressBound(uLong(text.size())) + 32;
    std::string gz(size, '\0');
    z_stream z{};
    ASSERT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
    z.next_in = reinterpret_cast<Bytef*>(text.data());
    z.avail_in = uInt(text.size());
    z.next_out = reinterpret_cast<Bytef*>(gz.data());
    z.avail_out = uInt(gz.size());
    ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    gz.resize(z.total_out);
    deflateEnd(&z);
    Scene scene = readModel(bytesOf(gz), "u.wrl.gz");
    ModelUsage u = measureModelUsage(bytesOf(gz), "u.wrl.gz", ModelOptions{}, scene);
    EXPECT_TRUE(u.gzip);
    EXPECT_EQ(u.fileBytes, gz.size());
    EXPECT_EQ(u.measuredBytes, text.size());
    EXPECT_EQ(u.neededBytes, plain.neededBytes);
}

TEST(ModelUsage, StlNeedsNumbersOnly) {
    std::string ascii = "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                        "   vertex 10 0 0\n   vertex 0 1.5 0\n  endloop\n endfacet\nendsolid s\n";
    Scene a = readModel(bytesOf(ascii), "a.stl");
    // 3 normal numbers (3 bytes) + "0 0 0" (3) + "10 0 0" (4) + "0 1.5 0" (5).
    EXPECT_EQ(measureModelUsage(bytesOf(ascii), "a.stl", ModelOptions{}, a).neededBytes,
              3u + 3 + 4 + 5);

    std::vector<std::byte> binary = encodeStl(a, StlEncoding::Binary);
    Scene b = readModel(binary, "b.stl");
    ModelUsage u = measureModelUsage(binary, "b.stl", ModelOptions{}, b);
    EXPECT_EQ(u.measuredBytes, 134u);
    EXPECT_EQ(u.neededBytes,
              4u + 48); // count + normal and corners; header, attribute not
}

} // namespace
} // namespace facet
