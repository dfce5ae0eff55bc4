#include "formats/vrml/vrml_writer.h"

#include "formats/io/atomic_file.h"
#include "formats/scene_lighting.h"
#include "formats/scene_view.h"
#include "formats/vrml/vrml_texture_transform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <system_error>
#include <tuple>

namespace facet {

namespace {

struct Writer {
    std::string out;

    void text(const char* s) { out += s; }
    void text(const std::string& s) { out += s; }
    void num(double v, const char* format = "%.9g") {
        char buf[40];
        if (!std::isfinite(v)) v = 0;
        std::snprintf(buf, sizeof buf, format, v);
        out += buf;
    }
    void vec(glm::vec3 v, const char* format = "%.9g") {
        num(v.x, format);
        out += ' ';
        num(v.y, format);
        out += ' ';
        num(v.z, format);
    }
    void color(glm::vec3 c) { vec(c, "%.6g"); }
    void boolean(bool b) { out += b ? "TRUE" : "FALSE"; }
    void quoted(const std::string& s) {
        out += '"';
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        out += '"';
    }
    void rotation(const glm::mat3& r) {
        glm::quat q = glm::quat_cast(r);
        if (q.w < 0) q = -q;
        float angle = 2.0f * std::acos(std::clamp(q.w, -1.0f, 1.0f));
        glm::vec3 axis(q.x, q.y, q.z);
        float len = glm::length(axis);
        if (len < 1e-12f)
            axis = glm::vec3(0, 0, 1), angle = 0;
        else
            axis /= len;
        vec(axis);
        out += ' ';
        num(angle);
    }
};

// A rotation + uniform positive scale + translation: scale s and the rotation R.
bool similarity(const glm::mat4& m, float& scale, glm::mat3& rotation) {
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1) return false;
    glm::mat3 a(m);
    if (!(glm::determinant(a) > 0)) return false;
    scale = std::cbrt(glm::determinant(a));
    glm::mat3 r = a / scale;
    glm::mat3 rtr = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(rtr[i][j] - (i == j ? 1.0f : 0.0f)) > 1e-5f) return false;
    rotation = r;
    return true;
}

// The texture a shape is drawn with (formats/scene.h: a valid image and one texcoord per
// vertex), or none.
std::optional<std::uint32_t> drawnTexture(const Scene& scene, const Shape& shape) {
    if (!shape.texture || *shape.texture >= scene.textures.size()) return std::nullopt;
    const SceneTexture& t = scene.textures[*shape.texture];
    if (t.image >= scene.textureImages.size()) return std::nullopt;
    const TextureImage& image = scene.textureImages[t.image];
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        return std::nullopt;
    const Mesh& mesh = scene.meshes[shape.mesh];
    if (mesh.texcoords.empty() || mesh.texcoords.size() != mesh.positions.size())
        return std::nullopt;
    return shape.texture;
}

// How a shape's texture matrix is written: as a VRML97 TextureTransform node, or baked into
// its texture coordinates when 6.49 cannot express it.
struct TextureTransformPlan {
    bool bake = false;
    std::string node; // " translation ... " fields of the node; empty: identity
};

TextureTransformPlan planTextureTransform(const glm::mat4& m) {
    TextureTransformPlan plan;
    if (m == glm::mat4(1.0f)) return plan;
    std::optional<vrml::TextureTransformFields> f = vrml::textureTransformFields(m);
    if (!f) {
        plan.bake = true;
        return plan;
    }
    Writer w;
    auto pair = [&](const char* name, glm::vec2 v) {
        w.text(name);
        w.num(v.x);
        w.text(" ");
        w.num(v.y);
    };
    if (f->translation != glm::vec2(0)) pair(" translation ", f->translation);
    if (f->scale != glm::vec2(1)) pair(" scale ", f->scale);
    if (f->rotation != 0) {
        w.text(" rotation ");
        w.num(f->rotation);
    }
    if (f->center != glm::vec2(0)) pair(" center ", f->center);
    plan.node = w.out;
    return plan;
}

// (s, t, 0, 1) through the texture matrix, divided by q' (2.10.2, 3.8.8).
std::vector<glm::vec2> bakedTexCoords(const std::vector<glm::vec2>& texcoords, const glm::mat4& m) {
    std::vector<glm::vec2> out(texcoords.size());
    for (std::size_t i = 0; i < texcoords.size(); ++i) {
        glm::vec4 r = m * glm::vec4(texcoords[i], 0.0f, 1.0f);
        glm::vec2 st(r.x, r.y);
        if (r.w != 0 && r.w != 1) st /= r.w;
        for (int k = 0; k < 2; ++k)
            if (!std::isfinite(st[k])) st[k] = 0;
        out[i] = st;
    }
    return out;
}

// The url by which a reader of a file in `directory` opens `file`; none when no url names it
// (formats/vrml/vrml_url.h turns backslashes into slashes).
std::optional<std::string> imageUrl(const std::string& file, const std::string& directory) {
    namespace fs = std::filesystem;
    auto resolved = [](const fs::path& p) {
        std::error_code ec;
        fs::path absolute = fs::absolute(p, ec);
        if (ec) return p.lexically_normal();
        fs::path canonical = fs::weakly_canonical(absolute, ec);
        return ec ? absolute.lexically_normal() : canonical;
    };
    const fs::path target = resolved(file);
    const fs::path relative =
        target.lexically_relative(resolved(directory.empty() ? "." : directory));
    const std::string path = (relative.empty() ? target : relative).generic_string();
    if (path.find('\\') != std::string::npos) return std::nullopt;
    // '#' starts a fragment and "name:" a scheme in a plain url, and browsers other than Facet
    // decode '%' escapes in any url: such paths go in a "file:" url, whose %XX escapes the
    // reader decodes.
    const std::size_t colon = path.find(':');
    if (path.find_first_of("#%") == std::string::npos &&
        (colon == std::string::npos || colon > path.find('/')))
        return path;
    std::string url = "file:";
    for (char ch : path)
        url += ch == '%' ? std::string("%25") : ch == '#' ? std::string("%23") : std::string(1, ch);
    return url;
}

void writePixelTexture(Writer& w, const TextureImage& image) {
    const int components = image.components >= 1 && image.components <= 4 ? image.components : 4;
    w.text("PixelTexture {\n      image " + std::to_string(image.width) + " " +
           std::to_string(image.height) + " " + std::to_string(components) + "\n");
    // SFImage (5.5): bottom row first, as TextureImage stores them; 0xII, 0xIIAA, 0xRRGGBB,
    // 0xRRGGBBAA.
    char buf[16];
    const std::uint8_t* p = image.rgba.data();
    for (int y = 0; y < image.height; ++y) {
        w.text("       ");
        for (int x = 0; x < image.width; ++x, p += 4) {
            std::uint32_t v = 0;
            switch (components) {
            case 1:
                v = p[0];
                break;
            case 2:
                v = std::uint32_t(p[0]) << 8 | p[3];
                break;
            case 3:
                v = std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
                break;
            default:
                v = std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                    std::uint32_t(p[2]) << 8 | p[3];
            }
            std::snprintf(buf, sizeof buf, " 0x%0*X", 2 * components, static_cast<unsigned>(v));
            w.text(buf);
        }
        w.text("\n");
    }
}

// PREFIX + index (built in place: GCC 12's -Wrestrict misfires on "literal" + std::string&&).
std::string nodeName(const char* prefix, std::size_t index) {
    std::string name(prefix);
    name += std::to_string(index);
    return name;
}

// How a shape uses its material, which decides the emissiveColor that makes the VRML97 file
// look as the source (the other fields are the same for every use).
enum class MaterialUse {
    Surface, // lit, the material's own ambient and diffuse colours
    Colored, // lit with per-vertex colours: GL_COLOR_MATERIAL replaces ambient and diffuse
    Lines,   // unlit lines and points: drawn in their emissiveColor (VRML97 6.24, 6.36)
};

// A material in VRML97 terms (6.27): ambientIntensity and the emissiveColor that carries what
// ambientIntensity cannot.
struct Vrml97Material {
    float ambientIntensity = 0;
    glm::vec3 emissive{0};
};

// The source lights a lit surface with sceneGlobalAmbient() g (formats/scene_lighting.h)
// times the material's ambient colour a; the VRML97 file has no global ambient, and gets an
// ambient-only DirectionalLight of g instead (encodeVrml2), which gives g * ambientIntensity *
// diffuse (6.27: the ambient colour is ambientIntensity * diffuseColor). ambientIntensity is
// the largest that leaves no channel above a, so the rest, g * (a - ambientIntensity *
// diffuse), is >= 0 and goes into the (constant) emissive colour: GL sums e + g * a (2.14.1),
// the same sum. With per-vertex colours both sides take the colour as ambient: no rest.
// Lines are unlit: their emissiveColor is the colour the source draws them in.
Vrml97Material vrml97Material(const Scene& scene, const SceneMaterial& m, MaterialUse use) {
    const glm::vec3 d(m.diffuse), a(m.ambient);
    const float g = sceneGlobalAmbient(scene);
    Vrml97Material out;
    out.emissive = glm::vec3(m.emission);
    if (m.ambientIntensity) { // the file's own (VRML97): the texture rules use it (4.14.5)
        out.ambientIntensity = std::clamp(*m.ambientIntensity, 0.0f, 1.0f);
    } else if (g > 0) {
        float ratio = 1.0f;
        for (int k = 0; k < 3; ++k)
            if (d[k] > 0) ratio = std::min(ratio, a[k] / d[k]);
        out.ambientIntensity = std::clamp(ratio, 0.0f, 1.0f);
    } else {
        float maxDiffuse = std::max({d.r, d.g, d.b});
        int k = d.r == maxDiffuse ? 0 : d.g == maxDiffuse ? 1 : 2;
        out.ambientIntensity = maxDiffuse > 0 ? std::clamp(a[k] / maxDiffuse, 0.0f, 1.0f) : 0.0f;
    }
    if (use == MaterialUse::Lines) {
        out.emissive = glm::vec3(unlitLineColor(scene, m));
    } else if (use == MaterialUse::Surface && g > 0) {
        const glm::vec3 rest = glm::max(a - out.ambientIntensity * d, glm::vec3(0.0f));
        out.emissive = glm::min(out.emissive + g * rest, glm::vec3(1.0f));
    }
    return out;
}

struct AppearanceState {
    const VrmlWriteOptions* options = nullptr;
    // (material, emissive colour) -> the DEF'd Material's name: Mat<index>, or Mat<index>_<n>
    // for a further use with another emissive colour.
    std::map<std::pair<std::uint32_t, std::array<float, 3>>, std::string> materials;
    std::vector<std::size_t> materialVariants; // per material: names made so far
    std::vector<bool> texturesWritten;         // DEF T<index> written
    // (material or -1, material name, texture or -1, TextureTransform fields) -> the DEF'd
    // Appearance's name.
    std::map<std::tuple<long long, std::string, long long, std::string>, std::string> appearances;
    std::size_t texturedAppearances = 0;
};

// The Material's name for this use, made (but not written) when new; `fresh` says so.
std::string materialName(const Scene& scene, std::uint32_t i, MaterialUse use,
                         AppearanceState& state, bool& fresh) {
    const glm::vec3 e = vrml97Material(scene, scene.materials[i], use).emissive;
    const auto key = std::make_pair(i, std::array<float, 3>{e.x, e.y, e.z});
    fresh = false;
    if (auto it = state.materials.find(key); it != state.materials.end()) return it->second;
    fresh = true;
    std::string name = nodeName("Mat", i);
    if (const std::size_t n = state.materialVariants[i]++; n > 0) {
        name += '_';
        name += std::to_string(n);
    }
    state.materials.emplace(key, name);
    return name;
}

void writeMaterialNode(Writer& w, const Scene& scene, std::uint32_t i, MaterialUse use,
                       const std::string& name, bool fresh) {
    if (!fresh) {
        w.text("    material USE " + name + "\n");
        return;
    }
    const SceneMaterial& m = scene.materials[i];
    const Vrml97Material v = vrml97Material(scene, m, use);
    w.text("    material DEF " + name + " Material {\n      diffuseColor ");
    w.color(glm::vec3(m.diffuse));
    w.text("\n      ambientIntensity ");
    w.num(v.ambientIntensity, "%.6g");
    w.text("\n      specularColor ");
    w.color(glm::vec3(m.specular));
    w.text("\n      emissiveColor ");
    w.color(v.emissive);
    w.text("\n      shininess ");
    w.num(std::clamp(m.shininess / 128.0f, 0.0f, 1.0f), "%.6g");
    w.text("\n      transparency ");
    w.num(std::clamp(1.0f - m.diffuse.a, 0.0f, 1.0f), "%.6g");
    w.text("\n    }\n");
}

void writeTextureNode(Writer& w, const Scene& scene, std::uint32_t i, AppearanceState& state) {
    const std::string name = nodeName("T", i);
    if (state.texturesWritten[i]) {
        w.text("    texture USE " + name + "\n");
        return;
    }
    state.texturesWritten[i] = true;
    const SceneTexture& t = scene.textures[i];
    const TextureImage& image = scene.textureImages[t.image];
    std::optional<std::string> url;
    if (image.fromFile && !state.options->embedTextures)
        url = imageUrl(image.source, state.options->directory);
    w.text("    texture DEF " + name + " ");
    if (url) {
        w.text("ImageTexture {\n      url ");
        w.quoted(*url);
        w.text("\n");
    } else {
        writePixelTexture(w, image);
    }
    if (!t.repeatS) w.text("      repeatS FALSE\n");
    if (!t.repeatT) w.text("      repeatT FALSE\n");
    w.text("    }\n");
}

// GL's material (ambient 0.2 = 0.25 * diffuse 0.8, no specular): the viewer's default.
constexpr const char* kDefaultMaterial =
    "material Material { diffuseColor 0.8 0.8 0.8 ambientIntensity 0.25 specularColor 0 0 0 "
    "shininess 0 }";

MaterialUse surfaceUse(const Mesh& mesh) {
    return mesh.colors.empty() ? MaterialUse::Surface : MaterialUse::Colored;
}

// `texture`: the shape's drawn texture; `transformNode`: its TextureTransform fields (empty:
// none written).
void writeAppearance(Writer& w, const Scene& scene, const Shape& shape, MaterialUse use,
                     std::optional<std::uint32_t> texture, const std::string& transformNode,
                     AppearanceState& state) {
    std::optional<std::uint32_t> material;
    if (shape.material && *shape.material < scene.materials.size()) material = shape.material;
    if (!material && !texture) {
        w.text(std::string("  appearance Appearance { ") + kDefaultMaterial + " }\n");
        return;
    }
    const bool lit = !material || scene.materials[*material].lit;
    bool freshMaterial = false;
    const std::string materialDef =
        material && lit ? materialName(scene, *material, use, state, freshMaterial) : "";
    auto key = std::make_tuple(material ? (long long)*material : -1LL, materialDef,
                               texture ? (long long)*texture : -1LL,
                               texture ? transformNode : std::string());
    if (auto it = state.appearances.find(key); it != state.appearances.end()) {
        w.text("  appearance USE " + it->second + "\n");
        return;
    }
    std::string name;
    if (texture) {
        name = nodeName("AT", state.texturedAppearances++);
    } else {
        name = nodeName("A", *material);
        if (materialDef.size() > nodeName("Mat", *material).size()) // Mat<i>_<n>: A<i>_<n>
            name += materialDef.substr(nodeName("Mat", *material).size());
    }
    state.appearances.emplace(key, name);
    w.text("  appearance DEF " + name + " Appearance {");
    if (!lit && !texture) {
        w.text(" }\n"); // VRML97 4.14.2: no Material, no lighting
        return;
    }
    w.text("\n");
    if (!material)
        w.text(std::string("    ") + kDefaultMaterial + "\n");
    else if (lit)
        writeMaterialNode(w, scene, *material, use, materialDef, freshMaterial);
    if (texture) {
        writeTextureNode(w, scene, *texture, state);
        if (!transformNode.empty())
            w.text("    textureTransform TextureTransform {" + transformNode + " }\n");
    }
    w.text("  }\n");
}

// texcoords: none, or one per position (TextureCoordinate; texCoordIndex defaults to coordIndex).
void writeFaceSet(Writer& w, const Mesh& mesh, const glm::mat4& transform, bool solid,
                  const std::string& def, const std::vector<glm::vec2>* texcoords) {
    const bool mirrored = glm::determinant(glm::mat3(transform)) < 0;
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    w.text("  geometry " + (def.empty() ? std::string() : "DEF " + def + " ") +
           "IndexedFaceSet {\n    solid ");
    w.boolean(solid);
    w.text("\n    coord Coordinate { point [\n");
    for (glm::vec3 p : mesh.positions) {
        w.text("      ");
        w.vec(glm::vec3(transform * glm::vec4(p, 1.0f)));
        w.text(",\n");
    }
    w.text("    ] }\n    normal Normal { vector [\n");
    for (glm::vec3 n : mesh.normals) {
        glm::vec3 t = normalMatrix * n;
        float len = glm::length(t);
        w.text("      ");
        w.vec(len > 0 ? t / len : n);
        w.text(",\n");
    }
    w.text("    ] }\n");
    if (!mesh.colors.empty()) {
        w.text("    color Color { color [\n");
        for (glm::u8vec4 c : mesh.colors) {
            w.text("      ");
            w.color(glm::vec3(c) / 255.0f);
            w.text(",\n");
        }
        w.text("    ] }\n");
    }
    if (texcoords) {
        w.text("    texCoord TextureCoordinate { point [\n");
        for (glm::vec2 st : *texcoords) {
            w.text("      ");
            w.num(st.x);
            w.text(" ");
            w.num(st.y);
            w.text(",\n");
        }
        w.text("    ] }\n");
    }
    w.text("    coordIndex [\n");
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (mirrored) std::swap(b, c);
        w.text("      " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) +
               " -1,\n");
    }
    w.text("    ]\n  }\n");
}

void writeLines(Writer& w, const SceneLines& l) {
    w.text(l.points ? "  geometry PointSet {\n" : "  geometry IndexedLineSet {\n");
    w.text("    coord Coordinate { point [\n");
    for (glm::vec3 p : l.positions) {
        w.text("      ");
        w.vec(glm::vec3(l.transform * glm::vec4(p, 1.0f)));
        w.text(",\n");
    }
    w.text("    ] }\n");
    if (!l.colors.empty()) {
        w.text("    color Color { color [\n");
        for (glm::u8vec4 c : l.colors) {
            w.text("      ");
            w.color(glm::vec3(c) / 255.0f);
            w.text(",\n");
        }
        w.text("    ] }\n");
    }
    if (!l.points) {
        w.text("    coordIndex [\n");
        for (std::size_t i = 0; i + 1 < l.indices.size(); i += 2)
            w.text("      " + std::to_string(l.indices[i]) + " " +
                   std::to_string(l.indices[i + 1]) + " -1,\n");
        w.text("    ]\n");
    }
    w.text("  }\n");
}

void writeLight(Writer& w, const SceneLight& l) {
    const char* type = l.kind == SceneLight::Kind::Directional ? "DirectionalLight"
                       : l.kind == SceneLight::Kind::Point     ? "PointLight"
                                                               : "SpotLight";
    w.text(std::string(type) + " {\n  on ");
    w.boolean(l.on);
    w.text("\n  color ");
    w.color(l.color);
    w.text("\n  intensity ");
    w.num(l.intensity, "%.6g");
    w.text("\n  ambientIntensity ");
    w.num(l.ambientIntensity, "%.6g");
    if (l.kind != SceneLight::Kind::Point) {
        w.text("\n  direction ");
        w.vec(l.direction);
    }
    if (l.kind != SceneLight::Kind::Directional) {
        w.text("\n  location ");
        w.vec(l.position);
        w.text("\n  attenuation ");
        w.vec(l.attenuation);
        // VRML 1.0 lights have no radius (0 in the scene): unbounded; VRML97 needs one.
        w.text("\n  radius ");
        w.num(l.radius > 0 ? l.radius : 3.0e38);
    }
    if (l.kind == SceneLight::Kind::Spot) {
        w.text("\n  beamWidth ");
        w.num(l.beamWidth);
        w.text("\n  cutOffAngle ");
        w.num(l.cutOffAngle);
    }
    w.text("\n}\n");
}

} // namespace

std::string encodeVrml2(const Scene& scene, const VrmlWriteOptions& options) {
    Writer w;
    w.text("#VRML V2.0 utf8\n# written by facet convert: the visual data of a ");
    w.text(scene.format.empty() ? std::string("scene") : scene.format);
    w.text(scene.format.empty() ? "\n" : " scene\n");
    if (scene.headlight) {
        w.text("NavigationInfo { headlight ");
        w.boolean(*scene.headlight);
        w.text(" }\n");
    }
    if (scene.background) {
        w.text("Background { skyColor [ ");
        w.color(*scene.background);
        w.text(" ] }\n");
    }
    if (scene.fog) {
        w.text("Fog { color ");
        w.color(scene.fog->color);
        w.text(scene.fog->exponential ? " fogType \"EXPONENTIAL\"" : " fogType \"LINEAR\"");
        w.text(" visibilityRange ");
        w.num(scene.fog->visibilityRange);
        w.text(" }\n");
    }
    for (const SceneViewpoint& v : scene.viewpoints) {
        glm::vec3 position(v.cameraToWorld[3]);
        glm::mat3 r(v.cameraToWorld);
        for (int i = 0; i < 3; ++i) {
            float len = glm::length(r[i]);
            if (len > 0) r[i] /= len;
        }
        w.text("Viewpoint {\n  position ");
        w.vec(position);
        w.text("\n  orientation ");
        w.rotation(r);
        w.text("\n  fieldOfView ");
        w.num(v.fieldOfView);
        if (!v.description.empty()) {
            w.text("\n  description ");
            w.quoted(v.description);
        }
        w.text("\n}\n");
    }
    // Scoped DirectionalLights go into a Group with the shapes they light (VRML97 6.16); every
    // other light at the top level, which lights the whole file.
    auto scopedDirectional = [&](std::size_t i) {
        return !scene.lights[i].global && scene.lights[i].kind == SceneLight::Kind::Directional;
    };
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (!scopedDirectional(i)) writeLight(w, scene.lights[i]);
    // The source's GL global ambient (formats/scene_lighting.h), which VRML97 does not have:
    // an ambient-only light at the top level, lighting the whole file (see vrml97Material).
    if (const float g = sceneGlobalAmbient(scene); g > 0 && !scene.shapes.empty()) {
        SceneLight ambient;
        ambient.intensity = 0;
        ambient.ambientIntensity = g;
        w.text("# GL's global ambient of the source, which VRML97 has not\n");
        writeLight(w, ambient);
    }
    std::vector<std::uint32_t> openGroup; // the scoped lights of the Group being written
    auto enterGroup = [&](const Shape& shape) {
        std::vector<std::uint32_t> lights;
        for (std::uint32_t i : shape.scopedLights)
            if (i < scene.lights.size() && scopedDirectional(i)) lights.push_back(i);
        if (lights == openGroup) return;
        if (!openGroup.empty()) w.text("] }\n");
        openGroup = lights;
        if (openGroup.empty()) return;
        w.text("Group { children [\n");
        for (std::uint32_t i : openGroup) writeLight(w, scene.lights[i]);
    };

    // Per shape: its drawn texture and how its texture matrix is written. A shape whose matrix
    // is baked into its texture coordinates has a mesh of its own.
    struct ShapePlan {
        bool drawn = false;
        std::optional<std::uint32_t> texture;
        TextureTransformPlan transform;
        float scale = 1;
        glm::mat3 rotation{1.0f};
        bool similar = false;
    };
    std::vector<ShapePlan> plans(scene.shapes.size());
    std::map<std::array<float, 16>, TextureTransformPlan> transformPlans;
    // Which meshes are shared by several shapes with similarity transforms: written once.
    std::vector<std::size_t> uses(scene.meshes.size(), 0);
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const Shape& s = scene.shapes[i];
        ShapePlan& plan = plans[i];
        plan.drawn = s.mesh < scene.meshes.size() && drawnWithoutViewer(scene, s);
        if (!plan.drawn) continue;
        plan.texture = drawnTexture(scene, s);
        if (plan.texture) {
            // The fit searches (formats/vrml/vrml_texture_transform.h): once per distinct matrix.
            std::array<float, 16> key;
            std::memcpy(key.data(), &s.textureTransform[0][0], sizeof key);
            auto it = transformPlans.find(key);
            if (it == transformPlans.end())
                it = transformPlans.emplace(key, planTextureTransform(s.textureTransform)).first;
            plan.transform = it->second;
        }
        plan.similar = !plan.transform.bake && similarity(s.transform, plan.scale, plan.rotation);
        if (plan.similar) ++uses[s.mesh];
    }
    // A shared mesh carries texture coordinates when one of its instances is textured.
    std::vector<bool> instancedTextured(scene.meshes.size(), false);
    for (std::size_t i = 0; i < scene.shapes.size(); ++i)
        if (plans[i].similar && uses[scene.shapes[i].mesh] > 1 && plans[i].texture)
            instancedTextured[scene.shapes[i].mesh] = true;
    std::vector<bool> defined(scene.meshes.size(), false);
    AppearanceState appearances;
    appearances.options = &options;
    appearances.materialVariants.assign(scene.materials.size(), 0);
    appearances.texturesWritten.assign(scene.textures.size(), false);
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const Shape& shape = scene.shapes[i];
        const ShapePlan& plan = plans[i];
        if (!plan.drawn) continue;
        enterGroup(shape);
        const Mesh& mesh = scene.meshes[shape.mesh];
        const std::string& transformNode = plan.transform.node;
        if (!(plan.similar && uses[shape.mesh] > 1)) {
            std::vector<glm::vec2> baked;
            const std::vector<glm::vec2>* texcoords = nullptr;
            if (plan.texture && plan.transform.bake) {
                baked = bakedTexCoords(mesh.texcoords, shape.textureTransform);
                texcoords = &baked;
            } else if (plan.texture) {
                texcoords = &mesh.texcoords;
            }
            w.text("Shape {\n");
            writeAppearance(w, scene, shape, surfaceUse(mesh), plan.texture, transformNode,
                            appearances);
            writeFaceSet(w, mesh, shape.transform, shape.solid, "", texcoords);
            w.text("}\n");
            continue;
        }
        w.text("Transform {\n  translation ");
        w.vec(glm::vec3(shape.transform[3]));
        w.text("\n  rotation ");
        w.rotation(plan.rotation);
        w.text("\n  scale ");
        w.vec(glm::vec3(plan.scale));
        w.text("\n  children Shape {\n");
        writeAppearance(w, scene, shape, surfaceUse(mesh), plan.texture, transformNode,
                        appearances);
        const std::string name = nodeName("M", shape.mesh);
        if (defined[shape.mesh]) {
            w.text("  geometry USE " + name + "\n");
        } else {
            defined[shape.mesh] = true;
            writeFaceSet(w, mesh, glm::mat4(1.0f), shape.solid, name,
                         instancedTextured[shape.mesh] ? &mesh.texcoords : nullptr);
        }
        w.text("  }\n}\n");
    }
    enterGroup(Shape{});
    for (const SceneLines& l : scene.lines) {
        w.text("Shape {\n");
        Shape asShape;
        asShape.material = l.material;
        writeAppearance(w, scene, asShape, MaterialUse::Lines, std::nullopt, "", appearances);
        writeLines(w, l);
        w.text("}\n");
    }
    return w.out;
}

void writeVrmlFile(const std::string& path, const Scene& scene, bool embedTextures) {
    VrmlWriteOptions options;
    options.directory = std::filesystem::path(path).parent_path().string();
    options.embedTextures = embedTextures;
    std::string text = encodeVrml2(scene, options);
    writeFileAtomically(path, std::as_bytes(std::span(text.data(), text.size())));
}

} // namespace facet
