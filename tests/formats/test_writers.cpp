// Tests of formats/io/atomic_file.h, formats/stl/stl_writer.h and formats/vrml/vrml_writer.h: exact
// bytes for tiny scenes, baked transforms, round trips through the readers (textures included:
// urls, embedded pixels, component counts, wraps, texture transforms kept or baked).
#include "formats/io/atomic_file.h"
#include "formats/model_file.h"
#include "formats/stl/stl.h"
#include "formats/stl/stl_writer.h"
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_texture.h"
#include "formats/vrml/vrml_writer.h"
#include "tests/support/test_files.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <sstream>
#include <stb_image_write.h>

namespace facet {
namespace {

std::string scratchDir() {
    std::string dir = std::filesystem::temp_directory_path() / "facet_test_writers";
    std::filesystem::create_directories(dir);
    return dir;
}

using test::readText;

std::span<const std::byte> bytesOf(const std::string& s) {
    return std::as_bytes(std::span(s.data(), s.size()));
}

// One right triangle in z = 0 (counter-clockwise seen from +z), drawn by `shapes` shapes.
Scene triangleScene(std::vector<glm::mat4> transforms) {
    Scene s;
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
    m.normals.assign(3, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
    for (const glm::mat4& t : transforms) {
        Shape shape;
        shape.transform = t;
        s.shapes.push_back(shape);
    }
    return s;
}

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
    std::string path = scratchDir() + "/atomic.bin";
    writeFileAtomically(path, bytesOf("first"));
    EXPECT_EQ(readText(path), "first");
    writeFileAtomically(path, bytesOf("second, longer"));
    EXPECT_EQ(readText(path), "second, longer");
    for (const auto& e : std::filesystem::directory_iterator(scratchDir()))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(AtomicFile, FailureNamesTheFileAndLeavesNothing) {
    std::string path = scratchDir() + "/no_such_dir/x.bin";
    try {
        writeFileAtomically(path, bytesOf("x"));
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(StlWriter, AsciiOfOneTriangleIsExact) {
    Scene s = triangleScene({glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0))});
    std::vector<std::byte> bytes = encodeStl(s, StlEncoding::Ascii, "t");
    std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    EXPECT_EQ(text, "solid t\n"
                    "  facet normal 0 0 1\n"
                    "    outer loop\n"
                    "      vertex 0.5 0 0\n"
                    "      vertex 1.5 0 0\n"
                    "      vertex 0.5 2 0\n"
                    "    endloop\n"
                    "  endfacet\n"
                    "endsolid t\n");
}

TEST(StlWriter, BinaryLayoutAndInstancesBaked) {
    Scene s = triangleScene({glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 3))});
    std::vector<std::byte> b = encodeStl(s, StlEncoding::Binary);
    ASSERT_EQ(b.size(), 84u + 2 * 50);
    std::string header(reinterpret_cast<const char*>(b.data()), 80);
    EXPECT_TRUE(header.starts_with("facet binary STL  "));
    EXPECT_EQ(header.find("solid"), std::string::npos);
    EXPECT_EQ(std::to_integer<int>(b[80]), 2);
    float f[12];
    std::memcpy(f, b.data() + 84 + 50, sizeof f); // second facet: normal, 3 corners
    EXPECT_EQ(glm::vec3(f[0], f[1], f[2]), glm::vec3(0, 0, 1));
    EXPECT_EQ(glm::vec3(f[3], f[4], f[5]), glm::vec3(0, 0, 3));
    EXPECT_EQ(glm::vec3(f[9], f[10], f[11]), glm::vec3(0, 2, 3));
    EXPECT_EQ(std::to_integer<int>(b[84 + 48]), 0); // attribute word
}

std::uint16_t attributeOf(const std::vector<std::byte>& stl, std::size_t facet) {
    const std::size_t at = 84 + 50 * facet + 48;
    return static_cast<std::uint16_t>(std::to_integer<unsigned>(stl[at]) |
                                      std::to_integer<unsigned>(stl[at + 1]) << 8);
}

TEST(StlWriter, FacetColoursInVisCamLayoutReadBack) {
    // Shape 0: vertex colours (their mean per facet); shape 1: a material; shape 2: the default
    // material; shape 3: none.
    Scene s = triangleScene({glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)});
    Mesh coloured = s.meshes[0];
    coloured.colors = {{255, 0, 0, 255}, {255, 0, 0, 255}, {0, 0, 255, 128}};
    s.meshes.push_back(coloured);
    s.shapes[0].mesh = 1;
    SceneMaterial green;
    green.diffuse = {0, 1, 0.5f, 1};
    s.materials = {green, SceneMaterial{}};
    s.shapes[1].material = 0;
    s.shapes[2].material = 1;
    std::vector<std::byte> b = encodeStl(s, StlEncoding::Binary);
    // Mean (170, 0, 85) -> 5 bits (21, 0, 10); green 0, 1, 0.5 -> (0, 31, 16).
    EXPECT_EQ(attributeOf(b, 0), 0x8000 | 21 << 10 | 0 << 5 | 10);
    EXPECT_EQ(attributeOf(b, 1), 0x8000 | 0 << 10 | 31 << 5 | 16);
    EXPECT_EQ(attributeOf(b, 2), 0);
    EXPECT_EQ(attributeOf(b, 3), 0);
    Scene back = readStl(b, "c.stl"); // Auto: VisCAM, bit 15 set on some facets
    ASSERT_EQ(back.meshes.size(), 1u);
    const Mesh& m = back.meshes[0];
    ASSERT_EQ(m.colors.size(), m.positions.size());
    auto facetColor = [&](std::size_t f) { return m.colors[m.indices[3 * f]]; };
    EXPECT_EQ(facetColor(0), glm::u8vec4(173, 0, 82, 255)); // round(21 * 255 / 31) ...
    EXPECT_EQ(facetColor(1), glm::u8vec4(0, 255, 132, 255));
    EXPECT_EQ(facetColor(2), glm::u8vec4(204, 204, 204, 255)); // no colour: neutral
    // Written again, the colours give the same words (5 bits survive the 8-bit round trip).
    EXPECT_EQ(encodeStl(back, StlEncoding::Binary), b);
    // Turned off: no colour bits.
    std::vector<std::byte> plain = encodeStl(s, StlEncoding::Binary, "facet", false);
    for (std::size_t f = 0; f < 4; ++f) EXPECT_EQ(attributeOf(plain, f), 0);
    EXPECT_TRUE(readStl(plain, "p.stl").meshes[0].colors.empty());
}

TEST(StlWriter, DefaultMaterialOnlyGivesNoColourBits) {
    Scene s = triangleScene({glm::mat4(1.0f), glm::mat4(1.0f)});
    s.materials = {SceneMaterial{}};
    s.shapes[0].material = 0;
    std::vector<std::byte> b = encodeStl(s, StlEncoding::Binary);
    EXPECT_EQ(attributeOf(b, 0), 0);
    EXPECT_EQ(attributeOf(b, 1), 0);
    EXPECT_TRUE(readStl(b, "d.stl").meshes[0].colors.empty());
}

TEST(StlWriter, LodLevelsPastTheFirstAreLeftOut) {
    Scene s = triangleScene({glm::mat4(1.0f), glm::mat4(1.0f)});
    SceneViewNode lod;
    lod.kind = SceneViewNode::Kind::Lod;
    lod.levels = 2;
    s.viewNodes.push_back(lod);
    s.shapes[0].viewNode = 0;
    s.shapes[1].viewNode = 0;
    s.shapes[1].viewLevel = 1;
    EXPECT_EQ(encodeStl(s, StlEncoding::Binary).size(), 84u + 50u);
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(StlWriter, MirroringTransformKeepsTheOutsideOutside) {
    Scene s = triangleScene({glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))});
    Scene back = readStl(encodeStl(s, StlEncoding::Binary), "mirror.stl");
    // Mirrored in x, the triangle's front (normal +z) must still face +z: corners swapped.
    ASSERT_EQ(back.meshes.size(), 1u);
    const Mesh& m = back.meshes[0];
    glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]],
              c = m.positions[m.indices[2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
}

TEST(StlWriter, AsciiBinaryAsciiIsExact) {
    Scene s = triangleScene({glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(1, 2, 3))});
    s.meshes[0].positions[1] = {0.1f, 1e-7f, 12345.678f};
    std::vector<std::byte> ascii = encodeStl(s, StlEncoding::Ascii);
    Scene a = readStl(ascii, "a.stl");
    std::vector<std::byte> binary = encodeStl(a, StlEncoding::Binary);
    Scene b = readStl(binary, "b.stl");
    EXPECT_EQ(encodeStl(b, StlEncoding::Ascii), ascii);
    EXPECT_EQ(encodeStl(a, StlEncoding::Binary), binary);
}

TEST(StlWriter, WriteFileFailureNamesTheFile) {
    std::string path = scratchDir() + "/missing_dir/x.stl";
    try {
        writeStlFile(path, triangleScene({glm::mat4(1.0f)}), StlEncoding::Binary);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
}

Scene readVrmlText(const std::string& text) {
    return readVrml(bytesOf(text), "written.wrl");
}

TEST(VrmlWriter, SharedMeshStaysSharedWithRigidPlacements) {
    glm::mat4 placed = glm::translate(glm::mat4(1.0f), glm::vec3(4, 0, 0)) *
                       glm::rotate(glm::mat4(1.0f), 1.0f, glm::vec3(0, 0, 1)) *
                       glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    Scene s = triangleScene({glm::mat4(1.0f), placed});
    SceneMaterial m;
    m.diffuse = {0.5f, 0.25f, 1.0f, 0.75f};
    m.ambient = {0.1f, 0.05f, 0.2f, 1};
    m.specular = {0.3f, 0.3f, 0.3f, 1};
    m.shininess = 64;
    s.materials.push_back(m);
    s.shapes[0].material = 0;
    s.shapes[1].material = 0;
    std::string text = encodeVrml2(s);
    EXPECT_TRUE(text.starts_with("#VRML V2.0 utf8\n"));
    EXPECT_NE(text.find("DEF M0 IndexedFaceSet"), std::string::npos) << text;
    EXPECT_NE(text.find("geometry USE M0"), std::string::npos) << text;
    EXPECT_NE(text.find("appearance USE A0"), std::string::npos) << text;
    Scene back = readVrmlText(text);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
    ASSERT_EQ(back.shapes.size(), 2u);
    EXPECT_EQ(back.meshes.size(), 1u);
    EXPECT_EQ(back.shapes[0].mesh, back.shapes[1].mesh);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(back.shapes[1].transform[c][r], placed[c][r], 1e-5f);
    ASSERT_EQ(back.materials.size(), 1u);
    EXPECT_EQ(back.materials[0].diffuse, m.diffuse);
    EXPECT_NEAR(back.materials[0].ambient.b, 0.2f, 1e-6f);
    EXPECT_EQ(back.materials[0].shininess, 64.0f);
}

TEST(VrmlWriter, NonRigidInstanceIsBakedAndMirroredWindingFixed) {
    glm::mat4 sheared(1.0f);
    sheared[1][0] = 0.5f; // x += 0.5 y
    glm::mat4 mirrored = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
    Scene s = triangleScene({glm::mat4(1.0f), sheared, mirrored});
    std::string text = encodeVrml2(s);
    EXPECT_EQ(text.find("USE"), std::string::npos) << text;
    Scene back = readVrmlText(text);
    ASSERT_EQ(back.shapes.size(), 3u);
    EXPECT_EQ(back.meshes.size(), 3u);
    EXPECT_EQ(sceneBounds(back).min, sceneBounds(s).min);
    EXPECT_EQ(sceneBounds(back).max, sceneBounds(s).max);
    const Mesh& m = back.meshes[back.shapes[2].mesh];
    glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]],
              c = m.positions[m.indices[2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f); // front still towards +z
}

TEST(VrmlWriter, SceneExtrasRoundTrip) {
    Scene s = triangleScene({glm::mat4(1.0f)});
    s.format = "vrml2"; // no global ambient, so no ambient light written (see below)
    s.meshes[0].colors = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
    s.headlight = false;
    s.background = glm::vec3(0.25f, 0.5f, 0.75f);
    SceneViewpoint v;
    v.description = "a \"quoted\" view";
    v.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                      glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0, 1, 0));
    v.fieldOfView = 0.5f;
    s.viewpoints.push_back(v);
    SceneLight spot;
    spot.kind = SceneLight::Kind::Spot;
    spot.position = {0, 5, 0};
    spot.direction = {0, -1, 0};
    spot.color = {1, 0.5f, 0.25f};
    spot.beamWidth = 0.25f;
    spot.cutOffAngle = 0.5f;
    s.lights.push_back(spot);
    SceneLines lines;
    lines.positions = {{0, 0, 0}, {1, 1, 1}};
    lines.indices = {0, 1};
    s.lines.push_back(lines);
    SceneMaterial unlit;
    unlit.lit = false;
    unlit.diffuse = glm::vec4(1);
    s.materials.push_back(unlit);
    s.shapes[0].material = 0;

    Scene back = readVrmlText(encodeVrml2(s));
    EXPECT_EQ(back.headlight, std::optional<bool>(false));
    EXPECT_EQ(back.background, s.background);
    ASSERT_EQ(back.viewpoints.size(), 1u);
    EXPECT_EQ(back.viewpoints[0].description, v.description);
    EXPECT_EQ(back.viewpoints[0].fieldOfView, 0.5f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(back.viewpoints[0].cameraToWorld[c][r], v.cameraToWorld[c][r], 1e-6f);
    ASSERT_EQ(back.lights.size(), 1u);
    EXPECT_EQ(back.lights[0].kind, SceneLight::Kind::Spot);
    EXPECT_EQ(back.lights[0].position, spot.position);
    EXPECT_EQ(back.lights[0].color, spot.color);
    EXPECT_EQ(back.lights[0].beamWidth, 0.25f);
    ASSERT_EQ(back.lines.size(), 1u);
    EXPECT_EQ(back.lines[0].indices.size(), 2u);
    ASSERT_EQ(back.meshes.size(), 1u);
    EXPECT_EQ(back.meshes[0].colors.size(), back.meshes[0].positions.size());
    ASSERT_TRUE(back.shapes[0].material);
    EXPECT_FALSE(back.materials[*back.shapes[0].material].lit);
}

TEST(VrmlWriter, ScopedDirectionalLightsStayScoped) {
    Scene s = triangleScene({glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)});
    s.format = "vrml2"; // no global ambient, so no ambient light written (see below)
    SceneLight scoped;
    scoped.direction = {1, 0, 0};
    scoped.global = false;
    SceneLight point; // a scoped PointLight (VRML 1.0) becomes global: VRML97 cannot scope it
    point.kind = SceneLight::Kind::Point;
    point.global = false;
    s.lights = {scoped, point};
    s.shapes[0].scopedLights = {0, 1};
    s.shapes[1].scopedLights = {0};
    std::string text = encodeVrml2(s);
    EXPECT_NE(text.find("Group { children [\nDirectionalLight"), std::string::npos) << text;
    Scene back = readVrmlText(text);
    ASSERT_EQ(back.lights.size(), 2u);
    EXPECT_EQ(back.lights[0].kind, SceneLight::Kind::Point);
    EXPECT_TRUE(back.lights[0].global);
    EXPECT_EQ(back.lights[1].direction, glm::vec3(1, 0, 0));
    EXPECT_FALSE(back.lights[1].global);
    ASSERT_EQ(back.shapes.size(), 3u);
    EXPECT_EQ(back.shapes[0].scopedLights, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(back.shapes[1].scopedLights, (std::vector<std::uint32_t>{1})); // one Group
    EXPECT_TRUE(back.shapes[2].scopedLights.empty());
}

// STL and VRML 1.0 are drawn with GL's global ambient of 0.2 (formats/scene_lighting.h),
// VRML97 has none: the writer adds an ambient-only DirectionalLight at the top level, chooses
// ambientIntensity so that 0.2 * ambientIntensity * diffuse stays within the ambient colour in
// every channel, and puts the rest into the emissive colour. (tests/frontends/
// test_convert_look.cpp renders both.)
TEST(VrmlWriter, GlobalAmbientOfTheSourceBecomesAnAmbientLight) {
    Scene s = triangleScene({glm::mat4(1.0f), glm::mat4(1.0f)});
    s.format = "vrml1";
    s.meshes.push_back(s.meshes[0]);
    s.meshes[1].colors.assign(3, glm::u8vec4(255, 0, 0, 255));
    s.shapes[1].mesh = 1;
    SceneMaterial m;
    m.ambient = {1, 0.5f, 0, 1}; // not a multiple of the diffuse colour
    m.diffuse = {0.2f, 0.3f, 0.9f, 1};
    m.emission = {0.1f, 0, 0, 1};
    s.materials.push_back(m);
    s.shapes[0].material = 0;
    s.shapes[1].material = 0;
    SceneLines lines;
    lines.positions = {{0, 0, 0}, {1, 1, 1}};
    lines.indices = {0, 1};
    lines.material = 0;
    s.lines.push_back(lines);
    const std::string text = encodeVrml2(s);
    EXPECT_NE(text.find("DirectionalLight {\n  on TRUE\n  color 1 1 1\n  intensity 0\n"
                        "  ambientIntensity 0.2\n"),
              std::string::npos)
        << text;
    // ambientIntensity min(1 / 0.2, 0.5 / 0.3, 0 / 0.9) = 0: emissive 0.1 + 0.2 * (1, 0.5, 0).
    EXPECT_NE(text.find("material DEF Mat0 Material {\n      diffuseColor 0.2 0.3 0.9\n"
                        "      ambientIntensity 0\n      specularColor 0 0 0\n"
                        "      emissiveColor 0.3 0.1 0\n"),
              std::string::npos)
        << text;
    // Per-vertex colours replace the ambient colour on both sides: the plain emissive colour.
    EXPECT_NE(text.find("material DEF Mat0_1 Material {\n      diffuseColor 0.2 0.3 0.9\n"
                        "      ambientIntensity 0\n      specularColor 0 0 0\n"
                        "      emissiveColor 0.1 0 0\n"),
              std::string::npos)
        << text;
    Scene back = readVrmlText(text);
    ASSERT_EQ(back.lights.size(), 1u);
    EXPECT_EQ(back.lights[0].intensity, 0.0f);
    EXPECT_EQ(back.lights[0].ambientIntensity, 0.2f);
    ASSERT_EQ(back.shapes.size(), 2u);
    for (const Shape& shape : back.shapes)
        EXPECT_EQ(shape.scopedLights, (std::vector<std::uint32_t>{0}));
    // Lines are drawn in the colour the source draws them in: VRML 1.0's emissive colour.
    ASSERT_EQ(back.lines.size(), 1u);
    ASSERT_TRUE(back.lines[0].material);
    EXPECT_EQ(back.materials[*back.lines[0].material].emission, glm::vec4(0.1f, 0, 0, 1));

    s.materials[0].emission = {0, 0, 0, 1}; // VRML 1.0 lines: the diffuse colour where black
    back = readVrmlText(encodeVrml2(s));
    ASSERT_EQ(back.lines.size(), 1u);
    EXPECT_EQ(back.materials[*back.lines[0].material].emission, glm::vec4(0.2f, 0.3f, 0.9f, 1));

    s.format = "vrml2"; // VRML97 source: nothing to make up for
    EXPECT_EQ(encodeVrml2(s).find("DirectionalLight"), std::string::npos);
    s.format = "stl-binary";
    s.shapes.clear();
    s.lines.clear(); // nothing lit: no light
    EXPECT_EQ(encodeVrml2(s).find("DirectionalLight"), std::string::npos);
}

TEST(VrmlWriter, ReadStlWrittenAsVrmlKeepsEveryTriangle) {
    Scene stl = readModelFile(std::string(FACET_TEST_DATA_DIR) + "/stl/cube_ascii.stl");
    Scene back = readVrmlText(encodeVrml2(stl));
    EXPECT_EQ(back.triangleCount(), stl.triangleCount());
    EXPECT_EQ(sceneBounds(back).min, sceneBounds(stl).min);
    EXPECT_EQ(sceneBounds(back).max, sceneBounds(stl).max);
}

// --- textures --------------------------------------------------------------------------------

const std::string kVrmlData = std::string(FACET_TEST_DATA_DIR) + "/vrml/";

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// Shape by shape, what texturing draws: the image (size, components, pixels), the wraps, the
// texture matrix (bit for bit) and the texture coordinate at every triangle corner.
void expectSameTexturing(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.shapes.size(), b.shapes.size());
    for (std::size_t i = 0; i < a.shapes.size(); ++i) {
        const Shape &sa = a.shapes[i], &sb = b.shapes[i];
        ASSERT_EQ(sa.texture.has_value(), sb.texture.has_value()) << "shape " << i;
        if (!sa.texture) continue;
        const SceneTexture &ta = a.textures[*sa.texture], &tb = b.textures[*sb.texture];
        EXPECT_EQ(ta.repeatS, tb.repeatS) << "shape " << i;
        EXPECT_EQ(ta.repeatT, tb.repeatT) << "shape " << i;
        const TextureImage &ia = a.textureImages[ta.image], &ib = b.textureImages[tb.image];
        EXPECT_EQ(ia.width, ib.width) << "shape " << i;
        EXPECT_EQ(ia.height, ib.height) << "shape " << i;
        EXPECT_EQ(ia.components, ib.components) << "shape " << i;
        EXPECT_TRUE(ia.rgba == ib.rgba) << "shape " << i << ": pixels differ";
        EXPECT_EQ(sa.textureTransform, sb.textureTransform) << "shape " << i;
        const Mesh &ma = a.meshes[sa.mesh], &mb = b.meshes[sb.mesh];
        ASSERT_EQ(ma.indices.size(), mb.indices.size()) << "shape " << i;
        for (std::size_t k = 0; k < ma.indices.size(); ++k)
            ASSERT_EQ(ma.texcoords[ma.indices[k]], mb.texcoords[mb.indices[k]])
                << "shape " << i << " corner " << k;
    }
}

// The quoted url of the first ImageTexture in `text`.
std::string firstUrl(const std::string& text) {
    std::size_t at = text.find("ImageTexture {\n      url \"");
    if (at == std::string::npos) return "";
    at = text.find('"', at) + 1;
    return text.substr(at, text.find('"', at) - at);
}

std::string freshDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(scratchDir()) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

void writeFile(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

const std::string kHeader = "#VRML V2.0 utf8\n";

std::string texturedBox(const std::string& url) {
    return kHeader +
           "Shape { appearance Appearance { material Material { } texture ImageTexture "
           "{ url \"" +
           url + "\" repeatT FALSE } } geometry Box { } }\n";
}

TEST(VrmlWriterTextures, ImageTextureFileKeepsItsUrlAndReadsBackTheSame) {
    Scene original = readModelFile(kVrmlData + "image_texture_v2.wrl");
    ASSERT_TRUE(original.warnings.empty()) << original.warnings[0];
    ASSERT_EQ(original.textureImages.size(), 1u);
    std::string out = freshDir("image_texture") + "/deep/er/out.wrl";
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    writeVrmlFile(out, original);
    std::string text = readText(out);
    // One texture node for the four shapes, one Appearance for the three that share it.
    EXPECT_EQ(count(text, "ImageTexture {"), 1u) << text;
    EXPECT_EQ(count(text, "texture USE T0"), 1u);
    EXPECT_EQ(count(text, "appearance USE AT0"), 2u);
    EXPECT_EQ(count(text, "PixelTexture"), 0u);
    EXPECT_EQ(count(text, "TextureTransform { scale 3 2 }"), 1u);
    EXPECT_EQ(count(text, "texCoordIndex"), 0u); // defaults to coordIndex (6.23)
    std::string url = firstUrl(text);
    EXPECT_TRUE(url.starts_with("../")) << url;
    EXPECT_TRUE(url.ends_with("/vrml/checker.png")) << url;
    Scene back = readModelFile(out);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
    EXPECT_EQ(back.textureImages.size(), 1u);
    EXPECT_TRUE(back.textureImages[0].fromFile);
    expectSameTexturing(original, back);
}

TEST(VrmlWriterTextures, UrlIsRelativeToTheOutputDirectory) {
    std::string root = freshDir("relative");
    std::filesystem::create_directories(root + "/images");
    std::filesystem::copy_file(kVrmlData + "checker.png", root + "/images/c.png");
    writeFile(root + "/models/m.wrl", texturedBox("../images/c.png"));
    Scene original = readModelFile(root + "/models/m.wrl");
    ASSERT_EQ(original.textureImages.size(), 1u);

    std::filesystem::create_directories(root + "/out/deep");
    writeVrmlFile(root + "/out/deep/o.wrl", original);
    EXPECT_EQ(firstUrl(readText(root + "/out/deep/o.wrl")), "../../images/c.png");
    writeVrmlFile(root + "/images/beside.wrl", original);
    EXPECT_EQ(firstUrl(readText(root + "/images/beside.wrl")), "c.png");
    // encodeVrml2 without a directory: relative to the current directory.
    EXPECT_EQ(firstUrl(encodeVrml2(original)),
              std::filesystem::relative(root + "/images/c.png").generic_string());
    for (const char* written : {"/out/deep/o.wrl", "/images/beside.wrl"}) {
        Scene back = readModelFile(root + written);
        EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
        expectSameTexturing(original, back);
        EXPECT_FALSE(back.textures[0].repeatT);
    }
}

TEST(VrmlWriterTextures, FileNamesAPlainUrlMightMisreadBecomeFileUrls) {
    std::string root = freshDir("file_urls");
    std::filesystem::copy_file(kVrmlData + "checker.png", root + "/a#b%.png");
    std::filesystem::copy_file(kVrmlData + "checker.png", root + "/c:d.png");
    std::filesystem::copy_file(kVrmlData + "checker.png", root + "/p%41.png");
    // The source names them with "file:" urls too ('#' would start a fragment).
    writeFile(root + "/m.wrl", texturedBox("file:a%23b%25.png"));
    writeFile(root + "/n.wrl", texturedBox("file:c:d.png"));
    writeFile(root + "/p.wrl", texturedBox("p%41.png")); // Facet reads plain urls literally
    for (auto [model, url] :
         {std::pair{"/m.wrl", "file:a%23b%25.png"}, std::pair{"/n.wrl", "file:c:d.png"},
          std::pair{"/p.wrl", "file:p%2541.png"}}) {
        Scene original = readModelFile(root + model);
        ASSERT_EQ(original.textureImages.size(), 1u) << model;
        writeVrmlFile(root + "/out.wrl", original);
        EXPECT_EQ(firstUrl(readText(root + "/out.wrl")), url);
        Scene back = readModelFile(root + "/out.wrl");
        EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
        expectSameTexturing(original, back);
    }
}

// One right triangle with texture coordinates, drawn textured by `shapes` shapes.
Scene texturedTriangles(std::size_t shapes, int components) {
    Scene s = triangleScene(std::vector<glm::mat4>(shapes, glm::mat4(1.0f)));
    s.meshes[0].texcoords = {{0, 0}, {1, 0}, {0, 1}};
    TextureImage image;
    image.source = "PixelTexture test";
    image.width = 2;
    image.height = 1;
    image.components = components;
    image.rgba = {10, 20, 30, 40, 250, 251, 252, 253};
    if (components <= 2) image.rgba = {10, 10, 10, 40, 250, 250, 250, 253};
    if (components % 2 == 1) image.rgba[3] = image.rgba[7] = 255;
    s.textureImages.push_back(image);
    s.textures.push_back({0, false, true});
    for (Shape& shape : s.shapes) shape.texture = 0;
    return s;
}

TEST(VrmlWriterTextures, PixelTexturesKeepTheirComponentCountAndPixels) {
    for (int components = 1; components <= 4; ++components) {
        Scene s = texturedTriangles(1, components);
        std::string text = encodeVrml2(s);
        EXPECT_NE(text.find("image 2 1 " + std::to_string(components) + "\n"), std::string::npos)
            << text;
        EXPECT_EQ(count(text, "repeatS FALSE"), 1u);
        EXPECT_EQ(count(text, "repeatT"), 0u); // TRUE is the default
        Scene back = readVrmlText(text);
        EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
        expectSameTexturing(s, back);
        EXPECT_FALSE(back.textureImages[0].fromFile);
    }
    // The exact pixel notation: 0xII, 0xIIAA, 0xRRGGBB, 0xRRGGBBAA, bottom row first.
    EXPECT_NE(encodeVrml2(texturedTriangles(1, 2)).find("image 2 1 2\n        0x0A28 0xFAFD\n"),
              std::string::npos);
    EXPECT_NE(encodeVrml2(texturedTriangles(1, 4)).find("0x0A141E28 0xFAFBFCFD\n"),
              std::string::npos);
    // A count outside 1..4 (not made by a reader) keeps every channel.
    Scene odd = texturedTriangles(1, 4);
    odd.textureImages[0].components = 0;
    EXPECT_EQ(readVrmlText(encodeVrml2(odd)).textureImages[0].components, 4);
}

TEST(VrmlWriterTextures, PixelTextureFilesRoundTrip) {
    for (const char* file : {"conformance/textures_v2.wrl", "texture_pixel_v2.wrl"}) {
        Scene original = readModelFile(kVrmlData + file);
        ASSERT_FALSE(original.textureImages.empty()) << file;
        std::string text = encodeVrml2(original);
        EXPECT_EQ(count(text, "ImageTexture"), 0u) << file;
        EXPECT_GT(count(text, "TextureTransform {"), 0u) << file;
        Scene back = readVrmlText(text);
        EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
        expectSameTexturing(original, back);
    }
    // Intensity (1, 2) and colour (3, 4) textures stay what they were (VRML97 table 4.5).
    std::string text = encodeVrml2(readModelFile(kVrmlData + "conformance/textures_v2.wrl"));
    EXPECT_NE(text.find("image 8 8 3\n"), std::string::npos);
    EXPECT_NE(text.find("image 4 4 1\n"), std::string::npos);
    EXPECT_NE(text.find("image 4 4 4\n"), std::string::npos);
}

TEST(VrmlWriterTextures, EmbeddingWritesTheImageFilesPixels) {
    Scene original = readModelFile(kVrmlData + "image_texture_v2.wrl");
    VrmlWriteOptions options;
    options.embedTextures = true;
    std::string text = encodeVrml2(original, options);
    EXPECT_EQ(count(text, "ImageTexture"), 0u);
    EXPECT_EQ(count(text, "PixelTexture {"), 1u);
    EXPECT_NE(text.find("image 64 64 3\n"), std::string::npos);
    Scene back = readVrmlText(text);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
    expectSameTexturing(original, back);

    // A grey PNG stays an intensity texture, by url and embedded.
    std::string root = freshDir("grey");
    const std::uint8_t grey[6] = {0, 50, 100, 150, 200, 250};
    ASSERT_TRUE(stbi_write_png((root + "/g.png").c_str(), 3, 2, 1, grey, 3));
    writeFile(root + "/m.wrl", texturedBox("g.png"));
    Scene g = readModelFile(root + "/m.wrl");
    ASSERT_EQ(g.textureImages.size(), 1u);
    ASSERT_EQ(g.textureImages[0].components, 1);
    writeVrmlFile(root + "/url.wrl", g);
    writeVrmlFile(root + "/embedded.wrl", g, true);
    EXPECT_NE(readText(root + "/embedded.wrl").find("image 3 2 1\n"), std::string::npos);
    for (const char* written : {"/url.wrl", "/embedded.wrl"})
        expectSameTexturing(g, readModelFile(root + written));
}

TEST(VrmlWriterTextures, BackslashInTheImagePathEmbedsIt) {
    Scene s = texturedTriangles(1, 3);
    s.textureImages[0].fromFile = true;
    s.textureImages[0].source = scratchDir() + "/back\\slash.png";
    std::string text = encodeVrml2(s);
    EXPECT_EQ(count(text, "ImageTexture"), 0u) << text;
    EXPECT_EQ(count(text, "PixelTexture {"), 1u);
    expectSameTexturing(s, readVrmlText(text));
}

TEST(VrmlWriterTextures, SharedTextureIsWrittenOnceAcrossMaterials) {
    Scene s = texturedTriangles(2, 3);
    s.meshes.push_back(s.meshes[0]);
    s.shapes[1].mesh = 1;
    s.shapes[1].transform = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0));
    SceneMaterial red, unlit;
    red.diffuse = {1, 0, 0, 1};
    unlit.lit = false;
    s.materials = {red, unlit};
    s.shapes[0].material = 0;
    s.shapes[1].material = 1;
    std::string text = encodeVrml2(s);
    EXPECT_EQ(count(text, "PixelTexture {"), 1u) << text;
    EXPECT_EQ(count(text, "texture DEF T0 "), 1u);
    EXPECT_EQ(count(text, "texture USE T0"), 1u);
    Scene back = readVrmlText(text);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
    expectSameTexturing(s, back);
    EXPECT_EQ(back.textures.size(), 1u);
    EXPECT_EQ(back.textureImages.size(), 1u);
    EXPECT_EQ(back.shapes[0].texture, back.shapes[1].texture);
    EXPECT_TRUE(back.materials[*back.shapes[0].material].lit);
    EXPECT_FALSE(back.materials[*back.shapes[1].material].lit);
}

TEST(VrmlWriterTextures, TextureTransformsVrmlCannotSayAreBakedAndInstancingKept) {
    // Three shapes of one mesh with rigid placements: two with a rotating transform (written as
    // TextureTransform, the mesh instanced), one with a shear (baked: a mesh of its own).
    glm::mat4 away = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2));
    Scene s = texturedTriangles(3, 3);
    s.shapes[1].transform = away;
    s.shapes[2].transform = 2.0f * away;
    s.shapes[2].transform[3][3] = 1;
    const glm::mat4 turned = vrml::textureTransformMatrix(glm::vec2(0.5f, 0.25f), 0.7f,
                                                          glm::vec2(2, -1), glm::vec2(0.5f));
    glm::mat4 sheared(1.0f);
    sheared[1][0] = 0.5f; // s' = s + 0.5 t
    sheared[3][1] = 0.125f;
    s.shapes[0].textureTransform = turned;
    s.shapes[1].textureTransform = sheared;
    s.shapes[2].textureTransform = turned;
    std::string text = encodeVrml2(s);
    EXPECT_EQ(count(text, "textureTransform TextureTransform"), 1u) << text;
    EXPECT_EQ(count(text, "appearance USE AT0"), 1u);
    EXPECT_EQ(count(text, "geometry USE M0"), 1u);
    Scene back = readVrmlText(text);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
    ASSERT_EQ(back.shapes.size(), 3u);
    EXPECT_EQ(back.meshes.size(), 2u);
    EXPECT_EQ(back.shapes[0].mesh, back.shapes[2].mesh);
    EXPECT_EQ(back.shapes[0].textureTransform, turned);
    EXPECT_EQ(back.shapes[2].textureTransform, turned);
    EXPECT_EQ(back.shapes[1].textureTransform, glm::mat4(1.0f));
    const Mesh& baked = back.meshes[back.shapes[1].mesh];
    ASSERT_EQ(baked.indices.size(), 3u);
    EXPECT_EQ(baked.texcoords[baked.indices[0]], glm::vec2(0, 0.125f));
    EXPECT_EQ(baked.texcoords[baked.indices[1]], glm::vec2(1, 0.125f));
    EXPECT_EQ(baked.texcoords[baked.indices[2]], glm::vec2(0.5f, 1.125f));

    // A projective matrix (q' = 1 + s) is divided out at the vertices.
    Scene p = texturedTriangles(1, 3);
    p.shapes[0].textureTransform[0][3] = 1.0f;
    Scene pb = readVrmlText(encodeVrml2(p));
    const Mesh& pm = pb.meshes[0];
    EXPECT_EQ(pm.texcoords[pm.indices[1]], glm::vec2(0.5f, 0)); // (1, 0, 0, 2)
    EXPECT_EQ(pm.texcoords[pm.indices[2]], glm::vec2(0, 1));
}

TEST(VrmlWriterTextures, UntexturableShapesAreWrittenUntextured) {
    // A texture without an image, or a mesh without texture coordinates: no texture node.
    Scene s = texturedTriangles(1, 3);
    s.textureImages[0].rgba.pop_back();
    EXPECT_EQ(count(encodeVrml2(s), "Texture"), 0u);
    Scene t = texturedTriangles(1, 3);
    t.meshes[0].texcoords.clear();
    EXPECT_EQ(count(encodeVrml2(t), "Texture"), 0u);
}

TEST(StlWriterTextures, TexturesChangeNothing) {
    Scene textured = readModelFile(kVrmlData + "image_texture_v2.wrl");
    Scene bare = textured;
    bare.textures.clear();
    bare.textureImages.clear();
    for (Shape& s : bare.shapes) s.texture.reset();
    for (StlEncoding e : {StlEncoding::Ascii, StlEncoding::Binary})
        EXPECT_TRUE(encodeStl(textured, e, "t") == encodeStl(bare, e, "t"));
}

} // namespace
} // namespace facet
