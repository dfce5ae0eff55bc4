#include "tests/support/golden_scenes.h"

#include <cctype>
#include <stdexcept>

namespace facet::test {
namespace {

// "frontends_corpus_" + the file name with every non-alphanumeric character as '_'.
std::string corpusGoldenName(std::string file) {
    for (char& ch : file)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return "frontends_corpus_" + file;
}

std::vector<GoldenScene> makeGoldenScenes() {
    const std::string sample = "samples/bracket.stl";
    const std::string vrml = "tests/data/vrml/";
    const std::vector<std::string> small{"--resolution", "200,150"};
    const std::vector<std::string> vrmlSize{"--resolution", "160,120"};
    auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    const std::string images = std::string(FACET_SOURCE_DIR) + "/tests/data/images/";
    const std::vector<std::string> textured{"--resolution", "320,240", "--up",
                                            "+Z",           "--view",  "iso"};
    std::vector<GoldenScene> scenes{
        // The sample model (tests/frontends/test_render_command.cpp).
        {"frontends_bracket_iso", sample, false, with(small, {"--up", "+Z", "--view", "iso"})},
        {"frontends_bracket_front_flat_chrome", sample, false,
         with(small,
              {"--up", "+Z", "--view", "front", "--shading", "flat", "--material", "chrome"})},
        {"frontends_bracket_top_gold_culled", sample, false,
         with(small, {"--up", "+Z", "--view", "top", "--cull", "back", "--material", "gold"})},
        // --texture on the sample (tests/frontends/test_render_texture.cpp): wood with the
        // default planar mapping, marble boxed, wood on a cylinder, marble on a sphere twice.
        {"frontends_bracket_texture_wood", sample, false,
         with(textured, {"--texture", images + "wood.png"})},
        {"frontends_bracket_texture_marble_box", sample, false,
         with(textured, {"--texture", images + "marble.png", "--texture-mapping", "box"})},
        {"frontends_bracket_texture_cylinder", sample, false,
         with(textured, {"--texture", images + "wood.png", "--texture-mapping", "cylinder"})},
        {"frontends_bracket_texture_sphere", sample, false,
         with(textured, {"--texture", images + "marble.png", "--texture-mapping", "sphere",
                         "--texture-repeat", "2"})},
        // Stereo and anti-aliasing (tests/frontends/test_render_stereo.cpp).
        {"frontends_stereo_bracket_red_blue_pop_in", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--stereo", "anaglyph"})},
        {"frontends_stereo_bracket_red_cyan_pop_out", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--stereo", "anaglyph", "--anaglyph",
                      "red-cyan", "--pop", "out"})},
        {"frontends_stereo_bracket_side_by_side", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--stereo", "side-by-side"})},
        {"frontends_stereo_bracket_anaglyph_colors", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--stereo", "anaglyph", "--anaglyph",
                      "red-cyan", "--anaglyph-colors", "--material", "gold"})},
        // An anaglyph greys the --texture image and the --grid colour too.
        {"frontends_stereo_bracket_texture_grid", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--stereo", "anaglyph", "--texture",
                      images + "wood.png", "--grid", "--grid-color", "0.9,0.4,0.1"})},
        {"frontends_bracket_anti_aliasing_8", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--anti-aliasing", "8"})},
        // --fog, --camera-azimuth/elevation/orthographic, --grid, --walk
        // (tests/frontends/test_render_camfog.cpp).
        {"frontends_bracket_fog_linear", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--fog", "linear"})},
        {"frontends_bracket_fog_exp2", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--fog", "exp2"})},
        {"frontends_bracket_azimuth30_elevation20", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--camera-azimuth-angle", "30",
                      "--camera-elevation-angle", "20"})},
        {"frontends_bracket_orthographic", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--camera-orthographic"})},
        {"frontends_bracket_grid", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--grid"})},
        {"frontends_bracket_walk_grid_fog", sample, false,
         with(small, {"--up", "+Z", "--walk", "--grid", "--fog", "linear"})},
        // The project's own VRML files (tests/frontends/test_info_convert.cpp).
        {"frontends_vrml_lights_overview", vrml + "lights_viewpoints_v2.wrl", false, vrmlSize},
        {"frontends_vrml_lights_top", vrml + "lights_viewpoints_v2.wrl", false,
         with(vrmlSize, {"--viewpoint", "top"})},
        {"frontends_vrml1_camera_materials", vrml + "camera_materials_v1.wrl", false, vrmlSize},
        {"frontends_vrml_lines_points", vrml + "lines_points_v2.wrl", false, vrmlSize},
        {"frontends_vrml_image_texture", vrml + "image_texture_v2.wrl", false, vrmlSize},
        {"frontends_vrml_extrusion", vrml + "extrusion_v2.wrl", false, vrmlSize},
        {"frontends_vrml_extrusion_texture", vrml + "extrusion_texture_v2.wrl", false, vrmlSize},
        {"frontends_vrml_billboard_lod", vrml + "billboard_lod_v2.wrl", false, vrmlSize},
        // The display modes (tests/frontends/test_render_display.cpp).
        {"frontends_bracket_iso_wireframe", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--mode", "wireframe"})},
        {"frontends_bracket_iso_points", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--mode", "points", "--point-size", "2"})},
        {"frontends_bracket_iso_solid_edges", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "-e"})},
        {"frontends_bracket_iso_solid_wireframe", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--mode", "solid+wireframe", "--edge-color",
                      "0.1,0.2,0.6"})},
        // --show-problems on the hand-made broken cube (tests/frontends/test_problem_overlay.cpp).
        {"frontends_broken_check_show_problems",
         "tests/data/stl/broken_check_ascii.stl",
         false,
         {"--resolution", "480,360", "--up", "+Z", "--view", "iso", "--show-problems"}},
        {"frontends_vrml_polygons_wireframe",
         vrml + "polygons_v2.wrl",
         false,
         {"--resolution", "240,180", "--mode", "wireframe", "--line-width", "2"}},
        // Cut sections (tests/frontends/test_render_cuts.cpp).
        {"frontends_bracket_cut_xz", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--cut", "xz"})},
        {"frontends_bracket_cut_back_half_cap", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--cut=-xz", "--cut-cap"})},
        {"frontends_bracket_cut_back_half_hatch", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--cut=-xz", "--cut-cap", "--cut-hatch"})},
        {"frontends_bracket_cut_two_planes_cap", sample, false,
         with(small, {"--up", "+Z", "--view", "iso", "--cut=-xz", "--cut", "yz", "--cut-offset",
                      "5", "--cut-cap"})},
        {"frontends_vrml_cut_sections_cap", vrml + "cut_sections_v2.wrl", false,
         with(vrmlSize, {"--view", "iso", "--cut", "0,0,-1,0.3", "--cut-cap"})},
        // Material transparency, sorted and blended (tests/frontends/test_transparency.cpp).
        {"frontends_vrml_transparency",
         vrml + "transparency_v2.wrl",
         false,
         {"--resolution", "240,150"}},
        // Sheets: several models in one picture (tests/frontends/test_render_tiling.cpp).
        {"frontends_tiling_three_models",
         sample,
         false,
         {"--resolution", "360,240", "--up", "+Z", "--view", "iso"},
         {"tests/data/stl/cube_viscam_binary.stl", vrml + "primitives_v2.wrl"}},
        {"frontends_tiling_failing_file",
         sample,
         false,
         {"--resolution", "360,240", "--tile", "3x1", "--background-color", "0.9,0.9,0.8"},
         {vrml + "tiling_broken_v2.wrl", "tests/data/stl/two_solids_ascii.stl"},
         1},
    };
    // Corpus VRML files: their own viewpoint, lights, background and materials
    // (tests/frontends/test_render_corpus.cpp).
    for (const char* file :
         {"threejs_house_vrml2.wrl", "freewrl_dilbert_hanim_lod.wrl",
          "freewrl_ses_elevationgrid.wrl", "castle_vrml2_reuse_switch.wrl",
          "castle_vrml2_proto_nested.wrl", "castle_vrml1_materials.wrl",
          "castle_vrml1_material_per_face_vertex.wrl", "castle_vrml1_cones_gzip.wrl.gz"})
        scenes.push_back({corpusGoldenName(file), file, true, vrmlSize});
    // Corpus STL files with the fitted iso camera and the file's up axis.
    for (auto [file, up] : {std::pair{"threejs_colored_viscam_binary.stl", "+Y"},
                            std::pair{"castle_simple_mesh_blender_binary.stl", "+Z"},
                            std::pair{"trimesh_teapot_blender_attr0x2020_binary.stl", "+Z"}})
        scenes.push_back(
            {corpusGoldenName(file), file, true, with(vrmlSize, {"--view", "iso", "--up", up})});
    return scenes;
}

} // namespace

const std::vector<GoldenScene>& goldenScenes() {
    static const std::vector<GoldenScene> scenes = makeGoldenScenes();
    return scenes;
}

const GoldenScene& goldenScene(const std::string& name) {
    for (const GoldenScene& scene : goldenScenes())
        if (scene.name == name) return scene;
    throw std::out_of_range("no golden scene called " + name);
}

std::string modelPath(const GoldenScene& scene) {
    return std::string(scene.inCorpus ? FACET_CORPUS_DIR : FACET_SOURCE_DIR) + "/" + scene.model;
}

std::vector<std::string> renderArguments(const GoldenScene& scene, const std::string& out,
                                         const std::vector<std::string>& extra) {
    std::vector<std::string> args{"render", modelPath(scene)};
    for (const std::string& more : scene.moreModels)
        args.push_back(std::string(FACET_SOURCE_DIR) + "/" + more);
    args.insert(args.end(), {"-o", out});
    args.insert(args.end(), scene.options.begin(), scene.options.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

} // namespace facet::test
