#include "frontends/viewer/model_texture.h"

namespace facet {

const std::vector<std::string>& textureMappingNames() {
    static const std::vector<std::string> names{"planar-xy", "planar-xz", "planar-yz",
                                                "box",       "cylinder",  "sphere"};
    return names;
}

std::string textureMappingName(TextureMapping mapping) {
    return textureMappingNames()[static_cast<std::size_t>(mapping)];
}

std::optional<TextureMapping> parseTextureMapping(std::string_view name) {
    const std::vector<std::string>& names = textureMappingNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<TextureMapping>(i);
    return std::nullopt;
}

} // namespace facet
