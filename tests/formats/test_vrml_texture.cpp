// tests/formats/test_vrml_texture.cpp: VRML textures into the scene model (formats/
// vrml_texture.h): ImageTexture found / missing / broken / not a regular file / too big / not
// local / disabled, url lists, one image per file, PixelTexture and SFImage validation,
// TextureTransform and Texture2Transform matrices, IndexedFaceSet texCoord / texCoordIndex,
// seams, the default mappings (face sets, ElevationGrid), the primitives' texture coordinates,
// VRML 1.0 Texture2 / TextureCoordinate2 / Texture2Transform and their inheritance.
#include "formats/vrml/texture_coords.h"
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_texture.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <stb_image_write.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

namespace facet {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(FACET_TEST_DATA_DIR) + "/vrml/";

std::span<const std::byte> bytesOf(const std::string& s) {
    return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

Scene read(const std::string& text, const VrmlOptions& options = {}) {
    return readVrml(bytesOf(text), "t.wrl", options);
}

std::string allWarnings(const Scene& s) {
    std::string out;
    for (const std::string& w : s.warnings) out += w + "\n";
    return out;
}

// A fresh directory for one test, removed at its end.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("facet_vrml_texture_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// A w x h PNG of `components` channels, top row first; pixel (x, y) channel c = 10 * (y * w +
// x) + c (top-left first, as PNG stores it).
void writeTestPng(const std::string& path, int w, int h, int components) {
    std::vector<std::uint8_t> pixels(std::size_t(w) * h * components);
    for (std::size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = std::uint8_t(10 * (i / components) + i % components);
    ASSERT_TRUE(stbi_write_png(path.c_str(), w, h, components, pixels.data(), w * components));
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

const std::string kHeader = "#VRML V2.0 utf8\n";

std::string texturedBox(const std::string& texture) {
    return "Shape { appearance Appearance { texture " + texture + " } geometry Box { } }\n";
}

// The texture coordinates of the vertices within 1e-5 of position p, rounded to 1e-5 (the
// primitives' rim point at 2 pi lies 1e-7 off the one at 0: both are found, as one).
std::set<std::pair<float, float>> texcoordsAt(const Mesh& m, glm::vec3 p) {
    std::set<std::pair<float, float>> out;
    auto round = [](float f) { return float(std::round(double(f) * 1e5) / 1e5); };
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (glm::length(m.positions[i] - p) < 1e-5f)
            out.emplace(round(m.texcoords[i].x), round(m.texcoords[i].y));
    return out;
}

glm::vec2 applyTexture(const glm::mat4& m, glm::vec2 st) {
    return glm::vec2(m * glm::vec4(st, 0, 1));
}

// --- ImageTexture ---------------------------------------------------------------------------

TEST(VrmlTexture, ImageTextureDecodesTheFileBottomRowFirst) {
    TempDir dir;
    writeTestPng(dir / "rgb.png", 2, 2, 3);
    writeFile(dir / "main.wrl", kHeader + texturedBox("ImageTexture { url \"rgb.png\" }"));
    Scene s = readVrmlFile(dir / "main.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.textureImages.size(), 1u);
    ASSERT_EQ(s.textures.size(), 1u);
    const TextureImage& image = s.textureImages[0];
    EXPECT_EQ(image.source, dir / "rgb.png");
    EXPECT_TRUE(image.fromFile);
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 2);
    EXPECT_EQ(image.components, 3);
    // PNG rows: top (0,1,2)(10,11,12), bottom (20,21,22)(30,31,32); stored bottom row first.
    const std::vector<std::uint8_t> expected = {20, 21, 22, 255, 30, 31, 32, 255,
                                                0,  1,  2,  255, 10, 11, 12, 255};
    EXPECT_EQ(image.rgba, expected);
    EXPECT_EQ(s.textures[0].image, 0u);
    EXPECT_TRUE(s.textures[0].repeatS);
    EXPECT_TRUE(s.textures[0].repeatT);
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].texture, std::optional<std::uint32_t>(0));
    EXPECT_EQ(s.shapes[0].textureTransform, glm::mat4(1.0f));
    EXPECT_EQ(s.meshes[s.shapes[0].mesh].texcoords.size(),
              s.meshes[s.shapes[0].mesh].positions.size());
}

TEST(VrmlTexture, ComponentsFollowTheFile) {
    TempDir dir;
    writeTestPng(dir / "grey.png", 1, 1, 1);
    writeTestPng(dir / "greyalpha.png", 1, 1, 2);
    writeTestPng(dir / "rgba.png", 1, 1, 4);
    std::vector<std::uint8_t> rgb = {200, 100, 50, 200, 100, 50, 200, 100, 50, 200, 100, 50};
    ASSERT_TRUE(stbi_write_jpg((dir / "photo.jpg").c_str(), 2, 2, 3, rgb.data(), 95));
    std::string text = kHeader;
    for (const char* f : {"grey.png", "greyalpha.png", "rgba.png", "photo.jpg"})
        text += texturedBox("ImageTexture { url \"" + std::string(f) + "\" }");
    writeFile(dir / "main.wrl", text);
    Scene s = readVrmlFile(dir / "main.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.textureImages.size(), 4u);
    EXPECT_EQ(s.textureImages[0].components, 1);
    EXPECT_EQ(s.textureImages[0].rgba, (std::vector<std::uint8_t>{0, 0, 0, 255}));
    EXPECT_EQ(s.textureImages[1].components, 2);
    EXPECT_EQ(s.textureImages[1].rgba, (std::vector<std::uint8_t>{0, 0, 0, 1}));
    EXPECT_EQ(s.textureImages[2].components, 4);
    EXPECT_EQ(s.textureImages[2].rgba, (std::vector<std::uint8_t>{0, 1, 2, 3}));
    EXPECT_EQ(s.textureImages[3].components, 3);
    EXPECT_EQ(s.textureImages[3].width, 2);
    EXPECT_NEAR(s.textureImages[3].rgba[0], 200, 3); // JPEG is lossy
}

TEST(VrmlTexture, FirstUrlThatLoadsWinsAndEachFileIsDecodedOnce) {
    TempDir dir;
    writeTestPng(dir / "a.png", 1, 1, 3);
    fs::create_directories(dir.path / "sub");
    writeFile(dir / "main.wrl",
              kHeader +
                  texturedBox("ImageTexture { url [ \"missing.png\" \"http://example.com/a.png\" "
                              "\"a.png\" ] }") +
                  texturedBox("ImageTexture { url \"sub/../a.png\" }") +
                  texturedBox("ImageTexture { url \"./a.png\" repeatT FALSE }") +
                  texturedBox("ImageTexture { url \"file:" + (dir / "a.png") + "\" }"));
    Scene s = readVrmlFile(dir / "main.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s); // a later url worked
    ASSERT_EQ(s.textureImages.size(), 1u);             // one file, decoded once
    ASSERT_EQ(s.textures.size(), 2u);                  // repeatT differs
    EXPECT_FALSE(s.textures[1].repeatT);
    ASSERT_EQ(s.shapes.size(), 4u);
    EXPECT_EQ(*s.shapes[0].texture, 0u);
    EXPECT_EQ(*s.shapes[1].texture, 0u);
    EXPECT_EQ(*s.shapes[2].texture, 1u);
    EXPECT_EQ(*s.shapes[3].texture, 0u);
    EXPECT_EQ(s.meshes.size(), 4u); // four Box nodes
}

TEST(VrmlTexture, MissingBrokenAndUnusableFilesWarnAndDrawUntextured) {
    TempDir dir;
    writeFile(dir / "broken.png", "not a png at all");
    fs::create_directories(dir.path / "folder.png");
    ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0); // must not block the reader
    writeTestPng(dir / "big.png", 4, 4, 3);
    const std::string text = kHeader + texturedBox("ImageTexture { url \"missing.png\" }") +
                             texturedBox("ImageTexture { url \"broken.png\" }") +
                             texturedBox("ImageTexture { url [ \"folder.png\" \"fifo.png\" ] }") +
                             texturedBox("ImageTexture { url \"https://example.com/x.png\" }") +
                             texturedBox("ImageTexture { url \"big.png\" }");
    writeFile(dir / "main.wrl", text);
    VrmlOptions options;
    options.maxTexturePixels = 15;
    Scene s = readVrmlFile(dir / "main.wrl", options);
    ASSERT_EQ(s.warnings.size(), 5u) << allWarnings(s);
    const std::string at = dir / "main.wrl";
    EXPECT_EQ(s.warnings[0],
              at + ":2:41: warning: ImageTexture not loaded: " + (dir / "missing.png") +
                  ": no such regular file: drawn untextured");
    EXPECT_EQ(s.warnings[1],
              at + ":3:41: warning: ImageTexture not loaded: " + (dir / "broken.png") +
                  ": cannot read image: unknown image type: drawn untextured");
    EXPECT_NE(s.warnings[2].find("folder.png: no such regular file; " + (dir / "fifo.png") +
                                 ": no such regular file: drawn untextured"),
              std::string::npos)
        << s.warnings[2];
    EXPECT_EQ(s.warnings[3],
              at + ":5:41: warning: ImageTexture not loaded: 'https://example.com/x.png': not "
                   "fetched: Facet reads local files only: drawn untextured");
    EXPECT_NE(s.warnings[4].find("image 4 x 4 has more than 15 pixels: drawn untextured"),
              std::string::npos)
        << s.warnings[4];
    EXPECT_TRUE(s.textures.empty());
    EXPECT_TRUE(s.textureImages.empty());
    ASSERT_EQ(s.shapes.size(), 5u);
    for (const Shape& shape : s.shapes) {
        EXPECT_FALSE(shape.texture);
        EXPECT_TRUE(s.meshes[shape.mesh].texcoords.empty());
    }
    // Too big a file: the Inline size cap applies.
    writeFile(dir / "small.wrl", kHeader + texturedBox("ImageTexture { url \"big.png\" }"));
    options = {};
    options.maxInlineBytes = 10;
    Scene capped = readVrmlFile(dir / "small.wrl", options);
    ASSERT_EQ(capped.warnings.size(), 1u);
    EXPECT_NE(capped.warnings[0].find(
                  "big.png: larger than the size limit of 10 bytes: drawn untextured"),
              std::string::npos)
        << capped.warnings[0];
}

TEST(VrmlTexture, AWarningOncePerTextureNodeNotPerUse) {
    Scene s = read(kHeader + "DEF A Appearance { texture ImageTexture { url \"none.png\" } }\n"
                             "Shape { appearance USE A geometry Box { } }\n"
                             "Shape { appearance USE A geometry Sphere { } }\n");
    EXPECT_EQ(s.warnings.size(), 1u) << allWarnings(s);
}

TEST(VrmlTexture, EmptyUrlsMeanNoTextureAndMovieTextureWarns) {
    Scene s = read(kHeader + texturedBox("ImageTexture { url [ \"\" ] }") +
                   texturedBox("ImageTexture { }") + texturedBox("MovieTexture { url \"m.mpg\" }"));
    ASSERT_EQ(s.warnings.size(), 1u) << allWarnings(s);
    EXPECT_EQ(s.warnings[0],
              "t.wrl:4:41: warning: MovieTexture is not supported: drawn untextured");
    for (const Shape& shape : s.shapes) EXPECT_FALSE(shape.texture);
}

TEST(VrmlTexture, TextureFilesCanBeDisabled) {
    TempDir dir;
    writeTestPng(dir / "a.png", 1, 1, 3);
    writeFile(dir / "main.wrl", kHeader + texturedBox("ImageTexture { url \"a.png\" }") +
                                    texturedBox("PixelTexture { image 1 1 1 0xFF }"));
    VrmlOptions off;
    off.allowTextureFiles = false;
    Scene s = readVrmlFile(dir / "main.wrl", off);
    ASSERT_EQ(s.warnings.size(), 1u) << allWarnings(s);
    EXPECT_NE(s.warnings[0].find("ImageTexture 'a.png' not loaded (texture files are disabled): "
                                 "drawn untextured"),
              std::string::npos);
    EXPECT_FALSE(s.shapes[0].texture);
    EXPECT_TRUE(s.shapes[1].texture); // PixelTexture reads no file
}

TEST(VrmlTexture, ImagesAreFoundNextToAGzippedFileAndInsideInlines) {
    TempDir dir;
    fs::create_directories(dir.path / "part");
    writeTestPng(dir / "part/a.png", 1, 1, 3);
    const std::string text = kHeader + texturedBox("ImageTexture { url \"a.png\" }");
    gzFile gz = gzopen((dir / "part/scene.wrl.gz").c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    gzwrite(gz, text.data(), unsigned(text.size()));
    gzclose(gz);
    Scene zipped = readVrmlFile(dir / "part/scene.wrl.gz");
    EXPECT_TRUE(zipped.warnings.empty()) << allWarnings(zipped);
    EXPECT_EQ(zipped.textureImages.size(), 1u);
    // Inline: the inlined file's urls are relative to that file; both uses share the image.
    writeFile(dir / "main.wrl", kHeader + "Inline { url \"part/scene.wrl.gz\" }\n" +
                                    texturedBox("ImageTexture { url \"part/a.png\" }"));
    Scene s = readVrmlFile(dir / "main.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    EXPECT_EQ(s.textureImages.size(), 1u);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.shapes[0].texture, s.shapes[1].texture);
}

// --- PixelTexture and SFImage ----------------------------------------------------------------

TEST(VrmlTexture, PixelTextureFileWithTransformTexCoordsAndDefaultMapping) {
    Scene s = readVrmlFile(kData + "texture_pixel_v2.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.textureImages.size(), 2u);
    ASSERT_EQ(s.textures.size(), 2u);
    const TextureImage& checker = s.textureImages[0];
    EXPECT_EQ(checker.width, 2);
    EXPECT_EQ(checker.height, 2);
    EXPECT_EQ(checker.components, 3);
    EXPECT_EQ(checker.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                       255, 255, 255, 255, 255}));
    EXPECT_EQ(checker.source, "PixelTexture " + kData + "texture_pixel_v2.wrl:6:32");
    EXPECT_FALSE(checker.fromFile);
    EXPECT_FALSE(s.textures[0].repeatS);
    EXPECT_TRUE(s.textures[0].repeatT);
    const TextureImage& grey = s.textureImages[1];
    EXPECT_EQ(grey.components, 2);
    EXPECT_EQ(grey.rgba, (std::vector<std::uint8_t>{0x80, 0x80, 0x80, 0xC0}));

    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(*s.shapes[0].texture, 0u);
    EXPECT_EQ(*s.shapes[1].texture, 0u);
    EXPECT_EQ(*s.shapes[2].texture, 1u);
    // 6.49: Tc' = -C x S x R x C x T x Tc with T (0.5, 0), R 90 degrees, S (2, 3), C (0.5,
    // 0.5): (0, 0) -> (0.5, 0) -> (1, 0.5) -> (-0.5, 1) -> (-1, 3) -> (-1.5, 2.5).
    glm::vec2 p = applyTexture(s.shapes[0].textureTransform, {0, 0});
    EXPECT_NEAR(p.x, -1.5f, 1e-6f);
    EXPECT_NEAR(p.y, 2.5f, 1e-6f);
    p = applyTexture(s.shapes[0].textureTransform, {1, 0});
    EXPECT_NEAR(p.x, -1.5f, 1e-6f);
    EXPECT_NEAR(p.y, 5.5f, 1e-6f);
    EXPECT_EQ(s.shapes[2].textureTransform, glm::mat4(1.0f));

    // texCoordIndex [4 1 2 3]: the corner at point 0 takes texture point 4.
    const Mesh& indexed = s.meshes[s.shapes[0].mesh];
    EXPECT_EQ(texcoordsAt(indexed, {0, 0, 0}), (std::set<std::pair<float, float>>{{0.25f, 0.75f}}));
    EXPECT_EQ(texcoordsAt(indexed, {2, 2, 0}), (std::set<std::pair<float, float>>{{1, 1}}));
    // No texCoordIndex: coordIndex chooses the texture points.
    const Mesh& byCoord = s.meshes[s.shapes[1].mesh];
    EXPECT_EQ(texcoordsAt(byCoord, {2, 2, 0}), (std::set<std::pair<float, float>>{{0.5f, 0.5f}}));
    EXPECT_EQ(texcoordsAt(byCoord, {0, 2, 0}), (std::set<std::pair<float, float>>{{0, 0.5f}}));
    // No texCoord: bounding box 4 x 2 x 0 from (1, 1, 1): S along X, T along Y, both / 4.
    const Mesh& mapped = s.meshes[s.shapes[2].mesh];
    EXPECT_EQ(texcoordsAt(mapped, {5, 3, 1}), (std::set<std::pair<float, float>>{{1, 0.5f}}));
    EXPECT_EQ(texcoordsAt(mapped, {1, 3, 1}), (std::set<std::pair<float, float>>{{0, 0.5f}}));
}

TEST(VrmlTexture, SfImageNotations) {
    Scene s = read(kHeader + texturedBox("PixelTexture { image 2 1 4 0xFF0000FF -1 }") +
                   texturedBox("PixelTexture { image 1 1 3 16711680 }") +
                   texturedBox("PixelTexture { image 1 1 1 0x7f }"));
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.textureImages.size(), 3u);
    EXPECT_EQ(s.textureImages[0].rgba,
              (std::vector<std::uint8_t>{255, 0, 0, 255, 255, 255, 255, 255}));
    EXPECT_EQ(s.textureImages[1].rgba, (std::vector<std::uint8_t>{255, 0, 0, 255}));
    EXPECT_EQ(s.textureImages[2].rgba, (std::vector<std::uint8_t>{127, 127, 127, 255}));
}

TEST(VrmlTexture, MalformedPixelTexturesWarn) {
    Scene s =
        read(kHeader + texturedBox("PixelTexture { image 2 2 3 0xFF0000 0x00FF00 }") +
             texturedBox("PixelTexture { image 1 1 5 0 }") +
             texturedBox("PixelTexture { image 1 1 1 256 }") +
             texturedBox("PixelTexture { image -1 1 1 0 }") +
             texturedBox("PixelTexture { image 1 1 1 0x10 0x20 }") +
             texturedBox("PixelTexture { image 0 0 0 }") + texturedBox("PixelTexture { image 2 }") +
             texturedBox("PixelTexture { image 1 1 2 0.5 }"));
    ASSERT_EQ(s.warnings.size(), 7u) << allWarnings(s);
    EXPECT_EQ(s.warnings[0], "t.wrl:2:62: warning: image of PixelTexture has 2 pixel value(s), "
                             "2 x 2 needs 4: drawn untextured");
    EXPECT_EQ(s.warnings[1], "t.wrl:3:62: warning: image of PixelTexture has 5.000000 "
                             "components, not 1, 2, 3 or 4: drawn untextured");
    EXPECT_EQ(s.warnings[2], "t.wrl:4:62: warning: image of PixelTexture pixel 0 (256.000000) "
                             "is not a whole number below 2^8: drawn untextured");
    EXPECT_EQ(s.warnings[3], "t.wrl:5:62: warning: image of PixelTexture has a width or height "
                             "that is not a whole number >= 0: drawn untextured");
    EXPECT_EQ(s.warnings[4], "t.wrl:6:62: warning: image of PixelTexture has 2 pixel value(s), "
                             "1 x 1 needs 1: the rest ignored");
    EXPECT_EQ(s.warnings[5], "t.wrl:8:62: warning: image of PixelTexture needs width, height and "
                             "components: drawn untextured");
    EXPECT_NE(s.warnings[6].find("pixel 0 (0.500000) is not a whole number below 2^16"),
              std::string::npos);
    ASSERT_EQ(s.shapes.size(), 8u);
    for (std::size_t i = 0; i < s.shapes.size(); ++i)
        EXPECT_EQ(s.shapes[i].texture.has_value(), i == 4) << i; // only the one with extras
    EXPECT_EQ(s.textureImages.size(), 1u);
    EXPECT_EQ(s.textureImages[0].rgba, (std::vector<std::uint8_t>{16, 16, 16, 255}));
}

// --- transforms -------------------------------------------------------------------------------

TEST(VrmlTexture, TransformMatricesFollowTheirSpecs) {
    // 6.49 with only one part each: translation moves, scale scales about -C, rotation turns
    // counter-clockwise.
    glm::mat4 t = vrml::textureTransformMatrix({0.25f, 0.5f}, 0, {1, 1}, {0, 0});
    EXPECT_EQ(applyTexture(t, {1, 1}), glm::vec2(1.25f, 1.5f));
    glm::mat4 sc = vrml::textureTransformMatrix({0, 0}, 0, {2, 4}, {0.5f, 0.5f});
    EXPECT_EQ(applyTexture(sc, {0, 0}), glm::vec2(0.5f, 1.5f)); // ((0 + .5) * 2 - .5, ...)
    glm::vec2 r =
        applyTexture(vrml::textureTransformMatrix({0, 0}, 1.5707963f, {1, 1}, {0, 0}), {1, 0});
    EXPECT_NEAR(r.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r.y, 1.0f, 1e-6f);
    // VRML 1.0: scale about the center, rotate about it, then translate.
    glm::mat4 v1 = vrml::texture2TransformMatrix({1, 0}, 1.5707963f, {2, 2}, {0.5f, 0.5f});
    glm::vec2 q = applyTexture(v1, {1, 0.5f}); // (0.5,0) -> (1,0) -> (0,1) -> (.5,1.5) -> (1.5,1.5)
    EXPECT_NEAR(q.x, 1.5f, 1e-6f);
    EXPECT_NEAR(q.y, 1.5f, 1e-6f);
}

TEST(VrmlTexture, TextureTransformNeedsATextureAndWarnsOnShortValues) {
    Scene s =
        read(kHeader + "Shape { appearance Appearance { textureTransform TextureTransform { "
                       "scale 2 2 } } geometry Box { } }\n"
                       "Shape { appearance Appearance { texture PixelTexture { image 1 1 1 0 } "
                       "textureTransform TextureTransform { scale 3 } } geometry Box { } }\n");
    ASSERT_EQ(s.warnings.size(), 1u) << allWarnings(s);
    EXPECT_EQ(s.warnings[0], "t.wrl:3:114: warning: scale of TextureTransform needs 2 number(s), "
                             "has 1: default used");
    EXPECT_FALSE(s.shapes[0].texture);
    EXPECT_EQ(s.shapes[0].textureTransform, glm::mat4(1.0f));
    EXPECT_TRUE(s.meshes[s.shapes[0].mesh].texcoords.empty());
    EXPECT_EQ(s.shapes[1].textureTransform, glm::mat4(1.0f));
}

// --- texture coordinates of face sets and grids -------------------------------------------------

TEST(VrmlTexture, SeamsSplitVerticesOfSmoothFaceSets) {
    // Two quads sharing the edge x = 1, smooth (creaseAngle 3): with texture coordinates that
    // agree on the edge they share its vertices; when they disagree (a seam) the edge's two
    // positions become two vertices each, with the same normal.
    const std::string quads =
        "coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 2 0 0, 2 1 0 ] }\n"
        "coordIndex [ 0 1 2 3 -1 1 4 5 2 -1 ] creaseAngle 3\n";
    const std::string texture = "appearance Appearance { texture PixelTexture { image 1 1 1 0 } }";
    Scene s = read(kHeader + "Shape { " + texture + " geometry IndexedFaceSet { " + quads +
                   "texCoord TextureCoordinate { point [ 0 0, 0.5 0, 0.5 1, 0 1, 1 0, 1 1 ] } "
                   "} }\n" +
                   "Shape { " + texture + " geometry IndexedFaceSet { " + quads +
                   "texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } "
                   "texCoordIndex [ 0 1 2 3 -1 0 1 2 3 -1 ] } }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    const Mesh& shared = s.meshes[s.shapes[0].mesh];
    const Mesh& seam = s.meshes[s.shapes[1].mesh];
    checkMesh(shared);
    checkMesh(seam);
    EXPECT_EQ(shared.positions.size(), 6u);
    EXPECT_EQ(seam.positions.size(), 8u);
    EXPECT_EQ(texcoordsAt(seam, {1, 0, 0}), (std::set<std::pair<float, float>>{{0, 0}, {1, 0}}));
    for (std::size_t i = 0; i < seam.positions.size(); ++i)
        EXPECT_EQ(seam.normals[i], glm::vec3(0, 0, 1));
}

TEST(VrmlTexture, BadTexCoordIndexWarnsAndUsesZero) {
    Scene s = read(kHeader + "Shape { appearance Appearance { texture PixelTexture { image 1 1 1 "
                             "0 } } geometry IndexedFaceSet {\n"
                             "coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] }\n"
                             "coordIndex [ 0 1 2 -1 ]\n"
                             "texCoord TextureCoordinate { point [ 0.5 0.5 ] }\n"
                             "texCoordIndex [ 0 7 ] } }\n");
    ASSERT_EQ(s.warnings.size(), 1u) << allWarnings(s);
    EXPECT_EQ(s.warnings[0], "t.wrl:6:15: warning: 2 corner(s) have no valid texture coordinate "
                             "(texCoordIndex or 1 texture coordinates too short): 0 0 used there");
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(texcoordsAt(m, {0, 0, 0}), (std::set<std::pair<float, float>>{{0.5f, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {1, 1, 0}), (std::set<std::pair<float, float>>{{0, 0}}));
}

TEST(VrmlTexture, TheSameGeometryTexturedAndNotIsTwoMeshes) {
    Scene s = read(kHeader + "Shape { geometry DEF B Box { } }\n" +
                   "Shape { appearance Appearance { texture PixelTexture { image 1 1 1 0 } } "
                   "geometry USE B }\n" +
                   "Shape { geometry USE B }\n");
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.shapes[0].mesh, s.shapes[2].mesh);
    EXPECT_NE(s.shapes[0].mesh, s.shapes[1].mesh);
    EXPECT_TRUE(s.meshes[s.shapes[0].mesh].texcoords.empty());
    EXPECT_EQ(s.meshes[s.shapes[1].mesh].positions.size(), 24u); // 6 faces x 4 corners
}

TEST(VrmlTexture, ElevationGridDefaultAndGivenTexCoords) {
    const std::string texture = "appearance Appearance { texture PixelTexture { image 1 1 1 0 } }";
    const std::string grid = "xDimension 3 zDimension 2 xSpacing 2 zSpacing 5 "
                             "height [ 0 0 0 0 0 0 ]";
    Scene s = read(kHeader + "Shape { " + texture + " geometry ElevationGrid { " + grid + " } }\n" +
                   "Shape { " + texture + " geometry ElevationGrid { " + grid +
                   " texCoord TextureCoordinate { point [ 0 0, 1 0, 2 0, 0 1, 1 1, 2 1 ] } } }\n" +
                   "Shape { " + texture + " geometry ElevationGrid { " + grid +
                   " texCoord TextureCoordinate { point [ 0 0 ] } } }\n");
    ASSERT_EQ(s.warnings.size(), 1u) << allWarnings(s);
    EXPECT_NE(s.warnings[0].find("TextureCoordinate of ElevationGrid has 1 points, needs 6: the "
                                 "default mapping used"),
              std::string::npos);
    // 6.17: s = x / 4, t = z / 5.
    const Mesh& byDefault = s.meshes[s.shapes[0].mesh];
    EXPECT_EQ(texcoordsAt(byDefault, {2, 0, 5}), (std::set<std::pair<float, float>>{{0.5f, 1}}));
    EXPECT_EQ(texcoordsAt(byDefault, {4, 0, 0}), (std::set<std::pair<float, float>>{{1, 0}}));
    const Mesh& given = s.meshes[s.shapes[1].mesh];
    EXPECT_EQ(texcoordsAt(given, {2, 0, 5}), (std::set<std::pair<float, float>>{{1, 1}}));
    EXPECT_EQ(texcoordsAt(given, {4, 0, 0}), (std::set<std::pair<float, float>>{{2, 0}}));
    const Mesh& tooShort = s.meshes[s.shapes[2].mesh];
    EXPECT_EQ(texcoordsAt(tooShort, {2, 0, 5}), (std::set<std::pair<float, float>>{{0.5f, 1}}));
}

TEST(TextureCoords, BoundingBoxMappingOrdersAxesAndBreaksTies) {
    Bounds box;
    box.extend({0, 0, 0});
    box.extend({1, 3, 2});
    BoxTexCoordMapping m = boxTexCoordMapping(box);
    EXPECT_EQ(m.sAxis, 1);
    EXPECT_EQ(m.tAxis, 2);
    EXPECT_EQ(boxTexCoord(m, {1, 3, 2}), glm::vec2(1, 2.0f / 3.0f));
    Bounds cube;
    cube.extend({-1, -1, -1});
    cube.extend({1, 1, 1});
    m = boxTexCoordMapping(cube); // all equal: X, then Y
    EXPECT_EQ(m.sAxis, 0);
    EXPECT_EQ(m.tAxis, 1);
    EXPECT_EQ(boxTexCoord(m, {0, 1, 0}), glm::vec2(0.5f, 1));
    Bounds flat;
    flat.extend({0, 0, 0});
    flat.extend({0, 2, 2}); // Y and Z tie: Y carries S
    m = boxTexCoordMapping(flat);
    EXPECT_EQ(m.sAxis, 1);
    EXPECT_EQ(m.tAxis, 2);
    Bounds point;
    point.extend({3, 3, 3});
    EXPECT_EQ(boxTexCoord(boxTexCoordMapping(point), {3, 3, 3}), glm::vec2(0, 0));
}

// --- primitives --------------------------------------------------------------------------------

Scene primitive(const std::string& geometry, int segments = 4) {
    VrmlOptions options;
    options.circleSegments = segments;
    return read(kHeader +
                    "Shape { appearance Appearance { texture PixelTexture { image 1 1 1 0 "
                    "} } geometry " +
                    geometry + " }\n",
                options);
}

using TexCoordSet = std::set<std::pair<float, float>>;

TEST(VrmlTexture, BoxFacesShowTheWholeImageUpright) {
    Scene s = primitive("Box { size 2 4 6 }");
    const Mesh& m = s.meshes[0];
    checkMesh(m);
    EXPECT_EQ(m.positions.size(), 24u);
    // Corner (+1, +2, +3): front (+Z) upper right (1, 1), right (+X) upper left (0, 1), top
    // (+Y, -Z up) lower right (1, 0).
    EXPECT_EQ(texcoordsAt(m, {1, 2, 3}), (TexCoordSet{{1, 1}, {0, 1}, {1, 0}}));
    // Corner (-1, -2, -3): back (-Z, seen from behind: -X is right) lower right (1, 0), left
    // (-X) lower left (0, 0), bottom (-Y, +Z up) lower left (0, 0).
    EXPECT_EQ(texcoordsAt(m, {-1, -2, -3}), (TexCoordSet{{1, 0}, {0, 0}}));
    // Corner (-1, +2, -3): back upper right (1, 1), left upper left (0, 1), top upper left.
    EXPECT_EQ(texcoordsAt(m, {-1, 2, -3}), (TexCoordSet{{1, 1}, {0, 1}}));
}

TEST(VrmlTexture, SphereWrapsFromTheBackWithASeam) {
    Scene s = primitive("Sphere { radius 2 }");
    const Mesh& m = s.meshes[0];
    checkMesh(m);
    // 4 segments, 2 rings: the equator points are +Z (s 0.5), +X (0.75), -Z (the seam: 0 and
    // 1), -X (0.25); t = 0.5 there.
    EXPECT_EQ(texcoordsAt(m, {0, 0, 2}), (TexCoordSet{{0.5f, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {2, 0, 0}), (TexCoordSet{{0.75f, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {-2, 0, 0}), (TexCoordSet{{0.25f, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {0, 0, -2}), (TexCoordSet{{0, 0.5f}, {1, 0.5f}}));
    // Poles: t 1 at +Y, 0 at -Y, s in the middle of each segment.
    EXPECT_EQ(texcoordsAt(m, {0, 2, 0}),
              (TexCoordSet{{0.625f, 1}, {0.875f, 1}, {0.125f, 1}, {0.375f, 1}}));
    EXPECT_EQ(texcoordsAt(m, {0, -2, 0}),
              (TexCoordSet{{0.625f, 0}, {0.875f, 0}, {0.125f, 0}, {0.375f, 0}}));
}

TEST(VrmlTexture, ConeSideAndBottom) {
    Scene s = primitive("Cone { bottomRadius 1 height 2 }");
    const Mesh& m = s.meshes[0];
    checkMesh(m);
    // Rim at +Z: side s 0.5 t 0; bottom (right side up with the top tilted towards -Z: +Z is
    // up in the image) (0.5, 1).
    EXPECT_EQ(texcoordsAt(m, {0, -1, 1}), (TexCoordSet{{0.5f, 0}, {0.5f, 1}}));
    EXPECT_EQ(texcoordsAt(m, {1, -1, 0}), (TexCoordSet{{0.75f, 0}, {1, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {0, -1, -1}), (TexCoordSet{{0, 0}, {1, 0}, {0.5f, 0}}));
    EXPECT_EQ(texcoordsAt(m, {0, -1, 0}), (TexCoordSet{{0.5f, 0.5f}}));
    // Apex: t 1, one s per segment.
    EXPECT_EQ(texcoordsAt(m, {0, 1, 0}),
              (TexCoordSet{{0.625f, 1}, {0.875f, 1}, {0.125f, 1}, {0.375f, 1}}));
}

TEST(VrmlTexture, CylinderSideAndCaps) {
    Scene s = primitive("Cylinder { radius 1 height 2 }");
    const Mesh& m = s.meshes[0];
    checkMesh(m);
    // Top rim at +Z: side (0.5, 1); top cap (right side up with the top tilted towards +Z:
    // -Z is up in the image) (0.5, 0).
    EXPECT_EQ(texcoordsAt(m, {0, 1, 1}), (TexCoordSet{{0.5f, 1}, {0.5f, 0}}));
    // Bottom rim at +Z: side (0.5, 0); bottom cap (+Z up) (0.5, 1).
    EXPECT_EQ(texcoordsAt(m, {0, -1, 1}), (TexCoordSet{{0.5f, 0}, {0.5f, 1}}));
    EXPECT_EQ(texcoordsAt(m, {1, 1, 0}), (TexCoordSet{{0.75f, 1}, {1, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {0, 1, -1}), (TexCoordSet{{0, 1}, {1, 1}, {0.5f, 1}}));
    EXPECT_EQ(texcoordsAt(m, {0, 1, 0}), (TexCoordSet{{0.5f, 0.5f}}));
}

TEST(VrmlTexture, OddSegmentCountsRunPastOneAcrossTheSeam) {
    Scene s = primitive("Cylinder { bottom FALSE top FALSE }", 3);
    const Mesh& m = s.meshes[0];
    float maxS = 0;
    for (glm::vec2 st : m.texcoords) maxS = std::max(maxS, st.x);
    EXPECT_NEAR(maxS, 1.0f + 1.0f / 6.0f, 1e-6f);
}

// --- VRML 1.0 -----------------------------------------------------------------------------------

TEST(VrmlTexture, Vrml1Texture2StateTransformsAndCoordinates) {
    Scene s = readVrmlFile(kData + "texture_v1.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.textureImages.size(), 1u);
    const TextureImage& image = s.textureImages[0];
    EXPECT_EQ(image.components, 4);
    EXPECT_EQ(image.rgba, (std::vector<std::uint8_t>{255, 0, 0, 128, 0, 0, 255, 255}));
    EXPECT_EQ(image.source, "Texture2 " + kData + "texture_v1.wrl:6:20");
    EXPECT_FALSE(image.fromFile);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_FALSE(s.textures[0].repeatS); // wrapS CLAMP
    EXPECT_TRUE(s.textures[0].repeatT);
    ASSERT_EQ(s.shapes.size(), 5u);
    // 1: Texture2Transforms composed in order (translation after the scale about 0.5 0.5).
    EXPECT_EQ(applyTexture(s.shapes[0].textureTransform, {0, 0}), glm::vec2(0.5f, -0.5f));
    EXPECT_EQ(applyTexture(s.shapes[0].textureTransform, {1, 1}), glm::vec2(2.5f, 1.5f));
    // textureCoordIndex [3 2 1 0]: point 0 takes texture point 3.
    EXPECT_EQ(texcoordsAt(s.meshes[s.shapes[0].mesh], {0, 0, 0}), (TexCoordSet{{0, 1}}));
    EXPECT_EQ(texcoordsAt(s.meshes[s.shapes[0].mesh], {4, 1, 0}), (TexCoordSet{{1, 0}}));
    // 2: the Separator restored the transform; no textureCoordIndex: bounding-box mapping
    // (4 x 1: s = x / 4, t = y / 4) although a TextureCoordinate2 is current.
    EXPECT_EQ(s.shapes[1].textureTransform, glm::mat4(1.0f));
    EXPECT_EQ(texcoordsAt(s.meshes[s.shapes[1].mesh], {4, 1, 0}), (TexCoordSet{{1, 0.25f}}));
    // 3: Cube inherits the texture; 4: after Texture2 {} untextured; 5: outside the
    // Separator untextured.
    for (int i : {0, 1, 2})
        EXPECT_EQ(s.shapes[std::size_t(i)].texture, std::optional<std::uint32_t>(0));
    EXPECT_EQ(s.meshes[s.shapes[2].mesh].positions.size(), 24u);
    EXPECT_FALSE(s.shapes[3].texture);
    EXPECT_FALSE(s.shapes[4].texture);
    EXPECT_TRUE(s.meshes[s.shapes[3].mesh].texcoords.empty());
}

TEST(VrmlTexture, Vrml1FilenameAndWrapWarnings) {
    TempDir dir;
    writeTestPng(dir / "a.png", 1, 1, 1);
    writeFile(dir / "main.wrl", "#VRML V1.0 ascii\n"
                                "Separator { Texture2 { filename \"a.png\" } Cube { } }\n"
                                "Separator { Texture2 { filename \"none.png\" wrapT SPIRAL } "
                                "Cube { } }\n");
    Scene s = readVrmlFile(dir / "main.wrl");
    ASSERT_EQ(s.warnings.size(), 2u) << allWarnings(s);
    EXPECT_NE(s.warnings[0].find(":3:50: warning: wrapT of Texture2 is 'SPIRAL', not REPEAT or "
                                 "CLAMP: REPEAT used"),
              std::string::npos)
        << s.warnings[0];
    EXPECT_NE(s.warnings[1].find(":3:13: warning: Texture2 not loaded: " + (dir / "none.png")),
              std::string::npos)
        << s.warnings[1];
    ASSERT_EQ(s.textureImages.size(), 1u);
    EXPECT_EQ(s.textureImages[0].components, 1);
    EXPECT_TRUE(s.shapes[0].texture);
    EXPECT_FALSE(s.shapes[1].texture);
}

} // namespace
} // namespace facet
