// tests/formats/test_vrml_corpus.cpp: every VRML file of shared/corpus (MANIFEST.tsv formats
// vrml1, vrml2, gz) loads without error, with the shape and triangle counts pinned; the
// textured ones load their textures once the images they name are supplied.
//
// How the counts were checked (by reading the files): castle_vrml2_reuse_switch has 3 Sphere
// Shapes in a Switch with no whichChoice (nothing drawn) and 3 USE of a 3-sphere column: 9
// shapes of 3 meshes, 960 triangles each (32 x 16 tessellation); admesh_block_vrml1 is 12
// triangles (the ADMesh cube); koin3d is 44 triangles; the gzip file equals the cones file.
// Textured shapes: castle texture_test draws 5 shapes under its Texture2 (Cone, Cylinder,
// Sphere, Cube, the face set; the last Sphere is outside the Separator); castle materials 6
// (4 primitives, 2 face sets before Texture2 { }); freewrl 8 (pinned from the reader: the
// ground grid, the Rasen box, Schiene boxes and their USEs).
#include "formats/io/image_io.h"
#include "formats/load_error.h"
#include "formats/model_file.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace facet {
namespace {

const std::string kCorpus = FACET_CORPUS_DIR;

struct Expected {
    const char* name;
    const char* format;
    std::size_t meshes, shapes, triangles, lines;
};

// Pinned from the reader's output once and checked against the files (see above).
const Expected kExpected[] = {
    {"admesh_block_vrml1.vrml", "vrml1", 1, 1, 12, 0},
    {"castle_vrml1_cones.wrl", "vrml1", 4, 4, 288, 20},
    {"castle_vrml1_cones_gzip.wrl.gz", "vrml1", 4, 4, 288, 20},
    {"castle_vrml1_material_per_face_vertex.wrl", "vrml1", 3, 3, 12, 0},
    {"castle_vrml1_materials.wrl", "vrml1", 11, 14, 3476, 0},
    {"castle_vrml1_normals.wrl", "vrml1", 4, 4, 8, 3},
    {"castle_vrml1_shape_hints.wrl", "vrml1", 6, 8, 3888, 0},
    {"castle_vrml1_texture_test.wrl", "vrml1", 6, 6, 2127, 0},
    {"castle_vrml1_wwwinline.wrl", "vrml1", 0, 0, 0, 0},
    {"assimp_helloworld_x3d2vrml.wrl", "vrml2", 1, 1, 960, 0},
    {"castle_vrml2_extrusion_concave_cap.wrl", "vrml2", 4, 4, 68, 0},
    {"castle_vrml2_indexed_line_set.wrl", "vrml2", 0, 0, 0, 6},
    {"castle_vrml2_normal_index_wrong.wrl", "vrml2", 1, 1, 2, 0},
    {"castle_vrml2_proto_nested.wrl", "vrml2", 30, 30, 360, 0},
    {"castle_vrml2_reuse_switch.wrl", "vrml2", 3, 9, 8640, 0},
    {"freewrl_dilbert_hanim_lod.wrl", "vrml2", 30, 60, 850, 0},
    {"freewrl_ses_elevationgrid.wrl", "vrml2", 13, 19, 2080, 0},
    {"koin3d_coin_export_vrml2.wrl", "vrml2", 1, 1, 44, 2},
    {"openvrml_bad_route_to_field.wrl", "vrml2", 0, 0, 0, 0},
    {"threejs_house_vrml2.wrl", "vrml2", 130, 216, 4532, 0},
};

TEST(VrmlCorpus, ManifestListsExactlyTheseFiles) {
    std::ifstream in(kCorpus + "/MANIFEST.tsv");
    std::string line;
    std::getline(in, line);
    std::size_t count = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> cols;
        std::stringstream ss(line);
        std::string col;
        while (std::getline(ss, col, '\t')) cols.push_back(col);
        if (cols.size() < 6 || !(cols[5] == "vrml1" || cols[5] == "vrml2" || cols[5] == "gz"))
            continue;
        ++count;
        bool listed = false;
        for (const Expected& e : kExpected) listed |= cols[0] == e.name;
        EXPECT_TRUE(listed) << cols[0];
    }
    EXPECT_EQ(count, std::size(kExpected));
}

TEST(VrmlCorpus, EveryFileLoadsWithPinnedCounts) {
    for (const Expected& e : kExpected) {
        SCOPED_TRACE(e.name);
        try {
            Scene s = readModelFile(kCorpus + "/" + e.name);
            EXPECT_EQ(s.format, e.format);
            EXPECT_EQ(s.meshes.size(), e.meshes);
            EXPECT_EQ(s.shapes.size(), e.shapes);
            EXPECT_EQ(s.triangleCount(), e.triangles);
            EXPECT_EQ(s.lines.size(), e.lines);
            for (const Mesh& m : s.meshes) checkMesh(m);
        } catch (const LoadError& error) {
            ADD_FAILURE() << error.what();
        }
    }
}

TEST(VrmlCorpus, DeliberatelyBrokenFilesWarnAtTheRightPlace) {
    Scene s = readModelFile(kCorpus + "/castle_vrml2_normal_index_wrong.wrl");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("castle_vrml2_normal_index_wrong.wrl:18:13: warning: "),
              std::string::npos)
        << s.warnings[0];
    Scene k = readModelFile(kCorpus + "/threejs_house_vrml2.wrl");
    ASSERT_EQ(k.warnings.size(), 1u);
    EXPECT_NE(k.warnings[0].find(":8:14: warning: intensity 1.8 of DirectionalLight out of range"),
              std::string::npos)
        << k.warnings[0];
    EXPECT_EQ(k.lights.size(), 3u);
    EXPECT_EQ(k.viewpoints.size(), 11u);
}

bool isTextureWarning(const std::string& w) {
    return w.find("ImageTexture not loaded:") != std::string::npos ||
           w.find("Texture2 not loaded:") != std::string::npos;
}

// The corpus leaves its texture images out on purpose (README): its textured files load
// untextured with a warning per texture node. Copied next to images made here (PNG data under
// the file names they ask for, GIF included: the decoder goes by content), they must load
// every texture.
TEST(VrmlCorpus, TexturedFilesWarnWithoutTheirImagesAndLoadThemWhenPresent) {
    struct Case {
        const char* name;
        const char* copyAs;              // below the scratch root
        std::vector<const char*> images; // below the scratch root
        std::size_t warnings, textured;  // without images: warnings; with: textured shapes
    };
    const Case cases[] = {
        {"castle_vrml1_texture_test.wrl", "a/b/c/t.wrl", {"textures/test_texture.png"}, 1, 5},
        {"castle_vrml1_materials.wrl", "a/b/m.wrl", {"textures/bricks2.jpg"}, 1, 6},
        {"assimp_helloworld_x3d2vrml.wrl", "h.wrl", {"earth-topo.png"}, 1, 1},
        {"freewrl_ses_elevationgrid.wrl",
         "s.wrl",
         {"Landschaft2.GIF", "Rasen.GIF", "Schiene.GIF"},
         5,
         8},
    };
    const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                       ("facet_corpus_textures_" + std::to_string(::getpid()));
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Scene bare = readModelFile(kCorpus + "/" + c.name);
        std::size_t textureWarnings = 0;
        for (const std::string& w : bare.warnings) textureWarnings += isTextureWarning(w);
        EXPECT_EQ(textureWarnings, c.warnings);
        EXPECT_TRUE(bare.textureImages.empty());
        std::filesystem::remove_all(root);
        std::filesystem::create_directories((root / c.copyAs).parent_path());
        std::filesystem::copy_file(kCorpus + "/" + c.name, root / c.copyAs);
        Image image;
        image.width = 2;
        image.height = 2;
        image.rgba.assign(16, 200);
        for (const char* name : c.images) {
            std::filesystem::create_directories((root / name).parent_path());
            writePng((root / name).string(), image);
        }
        Scene s = readModelFile((root / c.copyAs).string());
        for (const std::string& w : s.warnings) EXPECT_FALSE(isTextureWarning(w)) << w;
        EXPECT_EQ(s.textureImages.size(), c.images.size());
        std::size_t textured = 0;
        for (const Shape& shape : s.shapes)
            if (shape.texture) {
                ++textured;
                EXPECT_EQ(s.meshes[shape.mesh].texcoords.size(),
                          s.meshes[shape.mesh].positions.size());
            }
        if (c.textured > 0)
            EXPECT_EQ(textured, c.textured);
        else
            EXPECT_GE(textured, 5u);
        EXPECT_EQ(s.meshes.size() >= bare.meshes.size(), true);
        for (const Mesh& m : s.meshes) checkMesh(m);
    }
    std::filesystem::remove_all(root);
}

TEST(VrmlCorpus, TexturedCorpusFileUsesTheSpecMappings) {
    // castle_vrml1_texture_test: the face set has no textureCoordIndex: the bounding-box
    // mapping over [0 0 0, 2 0 0, 3 2 0, 2 4 0, 0 4 0] (4 along Y carries S, 3 along X T).
    const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                       ("facet_corpus_mapping_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root / "a/b/c");
    std::filesystem::create_directories(root / "textures");
    std::filesystem::copy_file(kCorpus + "/castle_vrml1_texture_test.wrl", root / "a/b/c/t.wrl");
    Image image;
    image.width = image.height = 1;
    image.rgba.assign(4, 255);
    writePng((root / "textures/test_texture.png").string(), image);
    Scene s = readModelFile((root / "a/b/c/t.wrl").string());
    std::filesystem::remove_all(root);
    ASSERT_EQ(s.shapes.size(), 6u);
    // Shapes: Cone, Cylinder, Sphere, Cube (Texture2Transform scaleFactor 2 2), the face set,
    // the Sphere outside the Separator (untextured).
    const glm::vec2 corner = glm::vec2(s.shapes[3].textureTransform * glm::vec4(1, 1, 0, 1));
    EXPECT_EQ(corner, glm::vec2(2, 2));
    EXPECT_EQ(s.shapes[0].textureTransform, glm::mat4(1.0f));
    const Mesh& faces = s.meshes[s.shapes[4].mesh];
    bool found = false;
    for (std::size_t i = 0; i < faces.positions.size(); ++i)
        if (faces.positions[i] == glm::vec3(3, 2, 0)) {
            EXPECT_EQ(faces.texcoords[i], glm::vec2(0.5f, 0.75f));
            found = true;
        }
    EXPECT_TRUE(found);
    EXPECT_FALSE(s.shapes[5].texture);
}

TEST(VrmlCorpus, GzipFileEqualsItsPlainTwin) {
    Scene a = readModelFile(kCorpus + "/castle_vrml1_cones.wrl");
    Scene b = readModelFile(kCorpus + "/castle_vrml1_cones_gzip.wrl.gz");
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t i = 0; i < a.meshes.size(); ++i) {
        EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
        EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
    }
}

} // namespace
} // namespace facet
