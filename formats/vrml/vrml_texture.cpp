#include "formats/vrml/vrml_texture.h"

#include "formats/load_error.h"
#include "formats/texture_file.h"
#include "formats/vrml/texture_coords.h"
#include "formats/vrml/vrml_build.h"
#include "formats/vrml/vrml_url.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::vrml {

namespace {

std::string placeOf(const Builder& b, std::uint32_t line, std::uint32_t column) {
    return b.name + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::uint32_t addImage(Builder& b, TextureImage image) {
    b.scene.textureImages.push_back(std::move(image));
    return static_cast<std::uint32_t>(b.scene.textureImages.size() - 1);
}

std::uint32_t addTexture(Builder& b, std::uint32_t image, bool repeatS, bool repeatT) {
    auto key = std::make_tuple(image, repeatS, repeatT);
    auto it = b.textures.textures.find(key);
    if (it != b.textures.textures.end()) return it->second;
    auto index = static_cast<std::uint32_t>(b.scene.textures.size());
    b.scene.textures.push_back({image, repeatS, repeatT});
    b.textures.textures.emplace(key, index);
    return index;
}

// The first url that decodes, as an image index; `reasons` collects why the others did not.
std::optional<std::uint32_t> imageFromUrls(Builder& b, const std::vector<std::string>& urls,
                                           std::string& reasons) {
    const std::string base = urlBaseDirectory(b);
    for (const std::string& url : urls) {
        LocalUrlPath local = localUrlPath(url, base);
        if (local.path.empty()) {
            reasons += " '" + url + "': " + local.reason + ";";
            continue;
        }
        const std::string canonical = canonicalPath(local.path);
        auto cached = b.textures.files.find(canonical);
        if (cached == b.textures.files.end()) {
            std::variant<std::uint32_t, std::string> result;
            try {
                // The rules of every texture file (formats/texture_file.h), VRML's limits.
                result = addImage(
                    b, readTextureImageFile(local.path, {.maxBytes = b.options.maxInlineBytes,
                                                         .maxPixels = b.options.maxTexturePixels}));
            } catch (const LoadError& e) {
                result = local.path + ": " + e.message();
            } catch (const std::runtime_error& e) {
                result = std::string(e.what());
            }
            cached = b.textures.files.emplace(canonical, std::move(result)).first;
        }
        if (const auto* index = std::get_if<std::uint32_t>(&cached->second)) return *index;
        reasons += " " + std::get<std::string>(cached->second) + ";";
    }
    return std::nullopt;
}

// The non-empty strings of a url field (VRML97 MFString, VRML 1.0 SFString).
std::vector<std::string> urlsOf(const Node& node, const char* field) {
    std::vector<std::string> urls;
    if (const Value* v = node.find(field))
        for (const std::string& s : v->strings)
            if (!s.empty()) urls.push_back(s);
    return urls;
}

std::optional<std::uint32_t> textureFromFile(Builder& b, const Node& node,
                                             const std::vector<std::string>& urls, bool repeatS,
                                             bool repeatT) {
    if (!b.options.allowTextureFiles) {
        b.warn(node, node.type + " '" + urls[0] +
                         "' not loaded (texture files are disabled): drawn untextured");
        return std::nullopt;
    }
    std::string reasons;
    std::optional<std::uint32_t> image = imageFromUrls(b, urls, reasons);
    if (!image) {
        reasons.pop_back();
        b.warn(node, node.type + " not loaded:" + reasons + ": drawn untextured");
        return std::nullopt;
    }
    return addTexture(b, *image, repeatS, repeatT);
}

std::optional<std::uint32_t> textureFromImage(Builder& b, const Node& node, const char* field,
                                              bool repeatS, bool repeatT) {
    std::optional<TextureImage> image = parseSfImage(b, node, field);
    if (!image) return std::nullopt;
    return addTexture(b, addImage(b, std::move(*image)), repeatS, repeatT);
}

bool wrapRepeats(Builder& b, const Node& node, const char* field) {
    const Value* v = node.find(field);
    if (!v || v->words.empty()) return true;
    if (v->words[0] == "REPEAT") return true;
    if (v->words[0] == "CLAMP") return false;
    b.warn(v->line, v->column,
           std::string(field) + " of " + node.type + " is '" + v->words[0] +
               "', not REPEAT or CLAMP: REPEAT used");
    return true;
}

glm::vec2 getVec2(Builder& b, const Node& node, const char* field, glm::vec2 fallback) {
    const Value* v = node.find(field);
    if (!v) return fallback;
    if (v->numbers.size() < 2) {
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " needs 2 number(s), has " +
                   std::to_string(v->numbers.size()) + ": default used");
        return fallback;
    }
    glm::vec2 out(float(v->numbers[0]), float(v->numbers[1]));
    for (int i = 0; i < 2; ++i)
        if (!std::isfinite(out[i])) out[i] = fallback[i];
    return out;
}

glm::mat4 translation2(glm::vec2 t) {
    return glm::translate(glm::mat4(1.0f), glm::vec3(t, 0.0f));
}

glm::mat4 rotation2(float radians) {
    return glm::rotate(glm::mat4(1.0f), radians, glm::vec3(0, 0, 1));
}

glm::mat4 scale2(glm::vec2 s) {
    return glm::scale(glm::mat4(1.0f), glm::vec3(s, 1.0f));
}

} // namespace

std::optional<std::uint32_t> vrml97Texture(Builder& b, const Node& texture) {
    const std::string& t = texture.type;
    if (t == "ImageTexture") {
        // 6.22: url [], repeatS TRUE, repeatT TRUE.
        std::vector<std::string> urls = urlsOf(texture, "url");
        if (urls.empty()) return std::nullopt;
        return textureFromFile(b, texture, urls, getBool(b, texture, "repeatS", true),
                               getBool(b, texture, "repeatT", true));
    }
    if (t == "PixelTexture") // 6.33: image 0 0 0, repeatS TRUE, repeatT TRUE.
        return textureFromImage(b, texture, "image", getBool(b, texture, "repeatS", true),
                                getBool(b, texture, "repeatT", true));
    if (t == "MovieTexture")
        b.warn(texture, "MovieTexture is not supported: drawn untextured");
    else if (!t.empty())
        b.warn(texture, "'" + t + "' is not a texture node: drawn untextured");
    return std::nullopt;
}

std::optional<std::uint32_t> vrml1Texture(Builder& b, const Node& texture2) {
    // Texture2: filename "", image 0 0 0, wrapS REPEAT, wrapT REPEAT.
    const bool repeatS = wrapRepeats(b, texture2, "wrapS");
    const bool repeatT = wrapRepeats(b, texture2, "wrapT");
    std::vector<std::string> urls = urlsOf(texture2, "filename");
    if (urls.empty()) {
        // VRML 1.0 writers also leave the quotes off a file name without spaces.
        if (const Value* v = texture2.find("filename"); v && !v->words.empty())
            urls.push_back(v->words[0]);
    }
    if (!urls.empty()) return textureFromFile(b, texture2, urls, repeatS, repeatT);
    return textureFromImage(b, texture2, "image", repeatS, repeatT);
}

// SFImage (ISO/IEC 14772-1 5.5): width height components, then width x height pixels bottom
// row first, each one integer in any notation (0xRRGGBB, decimal): 1 component 0xII, 2 0xIIAA,
// 3 0xRRGGBB, 4 0xRRGGBBAA (a negative 4-component value is read as its 32-bit two's
// complement, as some writers print them). Malformed: fewer pixels than the size says,
// components outside 1..4, a value that does not fit.
std::optional<TextureImage> parseSfImage(Builder& b, const Node& node, const char* field) {
    const Value* v = node.find(field);
    if (!v || v->numbers.empty()) return std::nullopt;
    auto bad = [&](const std::string& why) -> std::optional<TextureImage> {
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " " + why + ": drawn untextured");
        return std::nullopt;
    };
    const std::vector<double>& n = v->numbers;
    if (n.size() < 3) return bad("needs width, height and components");
    const double w = n[0], h = n[1], c = n[2];
    auto wholeNonNegative = [](double d) { return d >= 0 && d == std::floor(d) && d < 1e9; };
    if (!wholeNonNegative(w) || !wholeNonNegative(h))
        return bad("has a width or height that is not a whole number >= 0");
    if (w == 0 || h == 0) {
        if (n.size() > 3)
            return bad("is empty (" + std::to_string(long(w)) + " x " + std::to_string(long(h)) +
                       ") but lists pixels");
        return std::nullopt; // "0 0 0": no image
    }
    if (!(c >= 1 && c <= 4 && c == std::floor(c)))
        return bad("has " + std::to_string(c) + " components, not 1, 2, 3 or 4");
    const auto width = static_cast<std::uint64_t>(w), height = static_cast<std::uint64_t>(h);
    const std::uint64_t pixels = width * height;
    const std::uint64_t given = n.size() - 3;
    const std::string size = std::to_string(width) + " x " + std::to_string(height);
    if (pixels > b.options.maxTexturePixels)
        return bad("is " + size + ", more than " + std::to_string(b.options.maxTexturePixels) +
                   " pixels");
    if (given < pixels)
        return bad("has " + std::to_string(given) + " pixel value(s), " + size + " needs " +
                   std::to_string(pixels));
    if (given > pixels)
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " has " + std::to_string(given) +
                   " pixel value(s), " + size + " needs " + std::to_string(pixels) +
                   ": the rest ignored");
    const int components = static_cast<int>(c);
    const double limit = std::ldexp(1.0, 8 * components); // values are below 2^(8c)
    TextureImage image;
    image.source = node.type + " " + placeOf(b, v->line, v->column);
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.components = components;
    image.rgba.resize(pixels * 4);
    for (std::uint64_t i = 0; i < pixels; ++i) {
        double d = n[3 + i];
        if (components == 4 && d < 0 && d >= -2147483648.0) d += 4294967296.0;
        if (!(d >= 0 && d < limit && d == std::floor(d)))
            return bad("pixel " + std::to_string(i) + " (" + std::to_string(d) +
                       ") is not a whole number below 2^" + std::to_string(8 * components));
        const auto p = static_cast<std::uint32_t>(d);
        std::uint8_t* out = image.rgba.data() + 4 * i;
        switch (components) {
        case 1:
            out[0] = out[1] = out[2] = std::uint8_t(p), out[3] = 255;
            break;
        case 2:
            out[0] = out[1] = out[2] = std::uint8_t(p >> 8), out[3] = std::uint8_t(p);
            break;
        case 3:
            out[0] = std::uint8_t(p >> 16), out[1] = std::uint8_t(p >> 8);
            out[2] = std::uint8_t(p), out[3] = 255;
            break;
        default:
            out[0] = std::uint8_t(p >> 24), out[1] = std::uint8_t(p >> 16);
            out[2] = std::uint8_t(p >> 8), out[3] = std::uint8_t(p);
        }
    }
    return image;
}

glm::mat4 textureTransformMatrix(glm::vec2 translation, float rotation, glm::vec2 scale,
                                 glm::vec2 center) {
    // 6.49: Tc' = -C x S x R x C x T x Tc.
    return translation2(-center) * scale2(scale) * rotation2(rotation) * translation2(center) *
           translation2(translation);
}

glm::mat4 texture2TransformMatrix(glm::vec2 translation, float rotation, glm::vec2 scale,
                                  glm::vec2 center) {
    // VRML 1.0 Texture2Transform: Tc' = T x C x R x S x -C x Tc.
    return translation2(translation) * translation2(center) * rotation2(rotation) * scale2(scale) *
           translation2(-center);
}

glm::mat4 vrml97TextureTransform(Builder& b, const Node& n) {
    // 6.49: center 0 0, rotation 0, scale 1 1, translation 0 0.
    return textureTransformMatrix(
        getVec2(b, n, "translation", glm::vec2(0)), getFloat(b, n, "rotation", 0.0f),
        getVec2(b, n, "scale", glm::vec2(1)), getVec2(b, n, "center", glm::vec2(0)));
}

glm::mat4 vrml1Texture2Transform(Builder& b, const Node& n) {
    // translation 0 0, rotation 0, scaleFactor 1 1, center 0 0.
    return texture2TransformMatrix(
        getVec2(b, n, "translation", glm::vec2(0)), getFloat(b, n, "rotation", 0.0f),
        getVec2(b, n, "scaleFactor", glm::vec2(1)), getVec2(b, n, "center", glm::vec2(0)));
}

std::vector<glm::vec2> faceSetTexCoords(Builder& b, const Node& faceSet, const char* indexField,
                                        std::span<const glm::vec3> points,
                                        std::span<const double> coordIndex,
                                        const Triangulation& tri,
                                        const std::vector<glm::vec2>* texCoords,
                                        std::span<const double> index) {
    std::vector<glm::vec2> out(tri.corners.size(), glm::vec2(0.0f));
    if (!texCoords) {
        Bounds box;
        for (std::uint32_t corner : tri.corners)
            box.extend(points[std::size_t(coordIndex[corner])]);
        const BoxTexCoordMapping mapping = boxTexCoordMapping(box);
        for (std::size_t k = 0; k < out.size(); ++k)
            out[k] = boxTexCoord(mapping, points[std::size_t(coordIndex[tri.corners[k]])]);
        return out;
    }
    const std::span<const double> through = index.empty() ? coordIndex : index;
    std::size_t bad = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
        long long i = indexAt(through, tri.corners[k]);
        if (i >= 0 && std::size_t(i) < texCoords->size())
            out[k] = (*texCoords)[std::size_t(i)];
        else
            ++bad;
    }
    if (bad > 0) {
        const Value* v = faceSet.find(indexField);
        if (!v || index.empty()) v = faceSet.find("coordIndex");
        b.warn(v ? v->line : faceSet.line, v ? v->column : faceSet.column,
               std::to_string(bad) + " corner(s) have no valid texture coordinate (" + indexField +
                   " or " + std::to_string(texCoords->size()) +
                   " texture coordinates too short): 0 0 used there");
    }
    return out;
}

} // namespace facet::vrml
