// `facet render` on real STL files of ../shared/corpus (label: corpus): each renders, shows
// something (not only background), and fills the frame without leaving it. VRML files of the
// corpus: goldens with the file's own materials, lights, background and first viewpoint.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "tests/support/image_compare.h"

#include <cctype>
#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

struct Coverage {
    std::size_t modelPixels = 0;
    bool touchesBorder = false;
};

// Pixels that differ from the background colour.
Coverage coverage(const Image& image, glm::u8vec3 background) {
    Coverage c;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p =
                &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
            if (p[0] == background.r && p[1] == background.g && p[2] == background.b) continue;
            ++c.modelPixels;
            if (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1)
                c.touchesBorder = true;
        }
    return c;
}

class CorpusRender : public ::testing::TestWithParam<const char*> {};

TEST_P(CorpusRender, RendersFramedAndVisible) {
    std::string model = std::string(FACET_CORPUS_DIR) + "/" + GetParam();
    std::string out = test::testOutputPath(std::string("frontends_corpus_") + GetParam() + ".png");
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    std::ostringstream o, e;
    // Background pure black so that no lit pixel can equal it by chance.
    int code = runFacetCommandLine({"render", model, "-o", out, "--resolution", "160,120", "--view",
                                    "iso", "--background-color", "0,0,0"},
                                   o, e);
    ASSERT_EQ(code, 0) << e.str();
    Image image = readImage(out);
    Coverage c = coverage(image, {0, 0, 0});
    EXPECT_GT(c.modelPixels, 160u * 120u / 50) << "almost nothing drawn: " << out;
    EXPECT_FALSE(c.touchesBorder) << "the fitted camera cut the model off: " << out;
}

INSTANTIATE_TEST_SUITE_P(Stl, CorpusRender,
                         ::testing::Values("admesh_block_uppercase_sci_ascii.stl",
                                           "assimp_sphere_with_hole_ascii.stl",
                                           "castle_simple_mesh_blender_binary.stl",
                                           "threejs_colored_viscam_binary.stl",
                                           "threejs_pr2_head_pan_vcg_binary.stl",
                                           "trimesh_teapot_blender_attr0x2020_binary.stl",
                                           "trimesh_unit_cube_solidworks_binary.STL",
                                           "numpystl_bwb_quoted_name_ascii.stl"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                             std::string n = p.param;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

TEST(CorpusRender, EmptyStlRendersBackgroundWithAWarning) {
    std::string model = std::string(FACET_CORPUS_DIR) + "/trimesh_empty_blender_binary.stl";
    std::string out = test::testOutputPath("frontends_corpus_empty.png");
    std::ostringstream o, e;
    int code = runFacetCommandLine({"render", model, "-o", out, "--resolution", "32,24"}, o, e);
    ASSERT_EQ(code, 0) << e.str();
    EXPECT_NE(e.str().find("no triangles"), std::string::npos) << e.str();
    Image image = readImage(out);
    EXPECT_EQ(coverage(image, {51, 51, 51}).modelPixels, 0u);
}

// VRML goldens (160x120, the file's first viewpoint or the fitted front view, its lights,
// Background and materials). Regenerate with FACET_UPDATE_GOLDEN=1 and look at every one.
class CorpusVrmlGolden : public ::testing::TestWithParam<const char*> {};

std::string goldenName(std::string file) {
    for (char& ch : file)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return "frontends_corpus_" + file;
}

TEST_P(CorpusVrmlGolden, MatchesGolden) {
    std::string model = std::string(FACET_CORPUS_DIR) + "/" + GetParam();
    std::string name = goldenName(GetParam());
    std::string out = test::testOutputPath(name + ".png");
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    std::ostringstream o, e;
    int code = runFacetCommandLine({"render", model, "-o", out, "--resolution", "160,120"}, o, e);
    ASSERT_EQ(code, 0) << e.str();
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

INSTANTIATE_TEST_SUITE_P(Vrml, CorpusVrmlGolden,
                         ::testing::Values("threejs_house_vrml2.wrl",       // viewpoint, sky
                                           "freewrl_dilbert_hanim_lod.wrl", // PROTO viewpoint
                                           "freewrl_ses_elevationgrid.wrl", // grid, 3 lights
                                           "castle_vrml2_reuse_switch.wrl", // DEF in Switch
                                           "castle_vrml2_proto_nested.wrl", // PROTO colours
                                           "castle_vrml1_materials.wrl",    // VRML 1.0 mats
                                           "castle_vrml1_material_per_face_vertex.wrl",
                                           "castle_vrml1_cones_gzip.wrl.gz"), // gzip, VRML 1.0
                         [](const ::testing::TestParamInfo<const char*>& p) {
                             std::string n = p.param;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// Golden pictures of real STL files: per-facet colours (VisCAM/SolidView bits), a 50k-facet
// Blender export with several bodies, and a Z-up teapot, each with the fitted iso camera.
struct StlGoldenCase {
    const char* file;
    const char* up;
};

class CorpusStlGolden : public ::testing::TestWithParam<StlGoldenCase> {};

TEST_P(CorpusStlGolden, MatchesGolden) {
    const StlGoldenCase& c = GetParam();
    std::string model = std::string(FACET_CORPUS_DIR) + "/" + c.file;
    std::string name = goldenName(c.file);
    std::string out = test::testOutputPath(name + ".png");
    std::ostringstream o, e;
    int code = runFacetCommandLine(
        {"render", model, "-o", out, "--resolution", "160,120", "--view", "iso", "--up", c.up}, o,
        e);
    ASSERT_EQ(code, 0) << e.str();
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

INSTANTIATE_TEST_SUITE_P(
    Stl, CorpusStlGolden,
    ::testing::Values(StlGoldenCase{"threejs_colored_viscam_binary.stl", "+Y"},
                      StlGoldenCase{"castle_simple_mesh_blender_binary.stl", "+Z"},
                      StlGoldenCase{"trimesh_teapot_blender_attr0x2020_binary.stl", "+Z"}),
    [](const ::testing::TestParamInfo<StlGoldenCase>& p) {
        std::string n = p.param.file;
        for (char& ch : n)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return n;
    });

} // namespace
} // namespace facet
