#include "frontends/cli/texture_options.h"

#include "frontends/cli/option_checks.h"
#include "frontends/viewer/model_texture.h"
#include "frontends/viewer/texture_mapping.h"

#include <CLI/CLI.hpp>
#include <ostream>

namespace facet {

namespace {

constexpr float kMaxRepeat = 10000.0f;

} // namespace

void addTextureOptions(CLI::App& command, TextureCommandLine& line) {
    line.imageOption =
        command
            .add_option(
                "--texture", line.image,
                "Wrap the image IMAGE (PNG or JPEG; its top row at t = 1) around the model, lit: "
                "GL_MODULATE with the lit colour, mipmapped (LINEAR_MIPMAP_LINEAR, LINEAR, "
                "REPEAT). It "
                "replaces the file's textures; a VRML shape with texture coordinates keeps them, "
                "every "
                "other shape gets --texture-mapping. At most 256 MiB and 2^26 pixels, as a VRML "
                "ImageTexture")
            ->type_name("IMAGE");
    line.mappingOption =
        command
            .add_option(
                "--texture-mapping", line.mapping,
                "How --texture maps onto shapes without texture coordinates, over the model's "
                "bounding box (min m, extent e, centre c) in model coordinates, K = "
                "--texture-repeat. planar-xy: s = K (x - m_x) / e_x, t = K (y - m_y) / e_y "
                "(GL's OBJECT_LINEAR texgen); planar-xz, planar-yz likewise. box: per facet the "
                "planar mapping of the axis plane most perpendicular to its normal (largest "
                "|n| component; ties x, y, z), a seam where neighbours pick other planes. "
                "cylinder: about the --up axis through c, s = K theta / 360 deg, theta = "
                "atan2(v - c_v, u - c_u) in [0, 360) counter-clockwise about up, (u, v) = (x, "
                "y) for +Z, (y, x) for -Z, (z, x) for +Y, (x, z) for -Y, (y, z) for +X, (z, y) "
                "for -X; t = K (h - h_min) / e_h, h the coordinate along up. sphere: about c, s "
                "as cylinder, t = K (latitude / 180 deg + 1/2). Cylinder and sphere facets "
                "crossing the seam take the short way "
                "round. Default: planar on the two longest box axes (ties: x, y, z)")
            ->check(CLI::IsMember(textureMappingNames()));
    line.repeatOption =
        command
            .add_option("--texture-repeat", line.repeat,
                        "K: the image repeats K times across the mapping (0 < K <= 10000)")
            ->capture_default_str()
            ->check(finiteNumberIn(0, kMaxRepeat, true, false));
}

void applyTextureOptions(const TextureCommandLine& line, ViewSettings& settings) {
    if (!optionGiven(line.imageOption)) {
        for (const CLI::Option* o : {line.mappingOption, line.repeatOption})
            if (optionGiven(o)) throw CLI::ValidationError(o->get_name(), "needs --texture IMAGE");
        return;
    }
    if (line.image.empty()) throw CLI::ValidationError("--texture", "needs an image file");
    settings.texture.image = line.image;
    if (optionGiven(line.mappingOption))
        settings.texture.mapping = parseTextureMapping(line.mapping);
    settings.texture.repeat = line.repeat;
}

bool prepareTextureImage(const Scene& scene, const ViewSettings& settings,
                         FrameResources& resources, std::ostream& err) {
    try {
        prepareModelTexture(resources.modelTexture, scene, resources.bounds, settings.texture,
                            settings.up);
    } catch (const std::exception& e) {
        err << e.what() << "\n"; // formats/texture_file.h: the message names the image
        return false;
    }
    return true;
}

} // namespace facet
