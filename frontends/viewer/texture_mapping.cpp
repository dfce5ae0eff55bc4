#include "frontends/viewer/texture_mapping.h"

#include "formats/texture_file.h"
#include "frontends/viewer/scene_textures.h"

#include <cmath>
#include <numbers>

namespace facet {

namespace {

constexpr double kPi = std::numbers::pi;

// atan(z) for |z| <= 1: two half-angle steps atan(z) = 2 atan(z / (1 + sqrt(1 + z^2))) bring
// |z| below tan(pi / 16) < 0.2, where 13 terms of the Taylor series leave an error below 1e-19.
double atanUnit(double z) {
    for (int k = 0; k < 2; ++k) z = z / (1.0 + std::sqrt(1.0 + z * z));
    const double z2 = z * z;
    double sum = 0.0;
    for (int n = 12; n >= 0; --n) sum = 1.0 / double(2 * n + 1) - z2 * sum; // Horner, alternating
    return 4.0 * z * sum;
}

// The frame (u, v, h) of an up axis (see the header): axis indices and the sign of h.
struct UpFrame {
    int u, v, h;
    double hSign;
};

UpFrame upFrame(UpAxis up) {
    switch (up) {
    case UpAxis::PosX:
        return {1, 2, 0, 1.0};
    case UpAxis::NegX:
        return {2, 1, 0, -1.0};
    case UpAxis::PosY:
        return {2, 0, 1, 1.0};
    case UpAxis::NegY:
        return {0, 2, 1, -1.0};
    case UpAxis::PosZ:
        return {0, 1, 2, 1.0};
    case UpAxis::NegZ:
        return {1, 0, 2, -1.0};
    }
    return {0, 1, 2, 1.0};
}

// (x - m) / e of one axis, 0 for a flat axis.
double unitAlong(const Bounds& bounds, int axis, double x) {
    const double m = bounds.min[axis], e = double(bounds.max[axis]) - m;
    return e > 0.0 ? (x - m) / e : 0.0;
}

// theta / (2 pi) in [0, 1] of d in the (u, v) plane.
double turnOf(double du, double dv) {
    double theta = atan2Deterministic(dv, du);
    if (theta < 0.0) theta += 2.0 * kPi;
    return theta / (2.0 * kPi);
}

} // namespace

double atan2Deterministic(double y, double x) {
    if (x == 0.0 && y == 0.0) return 0.0;
    const double ax = std::fabs(x), ay = std::fabs(y);
    double a = ay <= ax ? atanUnit(ay / ax) : kPi / 2.0 - atanUnit(ax / ay);
    if (x < 0.0) a = kPi - a;
    return y < 0.0 ? -a : a;
}

std::array<int, 2> planarAxes(TextureMapping planar) {
    switch (planar) {
    case TextureMapping::PlanarXZ:
        return {0, 2};
    case TextureMapping::PlanarYZ:
        return {1, 2};
    default:
        return {0, 1};
    }
}

TextureMapping defaultPlanarMapping(const Bounds& bounds) {
    const glm::vec3 e = bounds.size();
    // The dropped axis is the shortest; among equal ones the later, so x and y win ties.
    int dropped = 2;
    if (e.y < e[dropped]) dropped = 1;
    if (e.x < e[dropped]) dropped = 0;
    return dropped == 2   ? TextureMapping::PlanarXY
           : dropped == 1 ? TextureMapping::PlanarXZ
                          : TextureMapping::PlanarYZ;
}

std::array<glm::vec4, 2> planarTexGenPlanes(const Bounds& bounds, TextureMapping planar,
                                            float repeat) {
    std::array<glm::vec4, 2> planes{};
    const std::array<int, 2> axes = planarAxes(planar);
    for (int k = 0; k < 2; ++k) {
        const int a = axes[std::size_t(k)];
        const float extent = bounds.max[a] - bounds.min[a];
        if (!(extent > 0.0f)) continue;
        const float scale = repeat / extent;
        planes[std::size_t(k)][a] = scale;
        planes[std::size_t(k)].w = -(scale * bounds.min[a]);
    }
    return planes;
}

TextureMapping boxPlane(glm::dvec3 n) {
    const glm::dvec3 a = glm::abs(n);
    if (a.x >= a.y && a.x >= a.z) return TextureMapping::PlanarYZ;
    if (a.y >= a.z) return TextureMapping::PlanarXZ;
    return TextureMapping::PlanarXY;
}

std::array<glm::vec2, 3> generatedTexCoords(TextureMapping mapping, const Bounds& bounds, UpAxis up,
                                            float repeat,
                                            const std::array<glm::dvec3, 3>& corners) {
    const double k = repeat;
    std::array<glm::dvec2, 3> st{};
    if (mapping != TextureMapping::Cylinder && mapping != TextureMapping::Sphere) {
        const TextureMapping plane =
            mapping == TextureMapping::Box
                ? boxPlane(glm::cross(corners[1] - corners[0], corners[2] - corners[0]))
                : mapping;
        const std::array<int, 2> axes = planarAxes(plane);
        for (std::size_t i = 0; i < 3; ++i)
            st[i] = {unitAlong(bounds, axes[0], corners[i][axes[0]]),
                     unitAlong(bounds, axes[1], corners[i][axes[1]])};
    } else {
        const UpFrame f = upFrame(up);
        const glm::dvec3 c = glm::dvec3(bounds.min) + 0.5 * glm::dvec3(bounds.size());
        std::array<bool, 3> onAxis{};
        for (std::size_t i = 0; i < 3; ++i) {
            const glm::dvec3 d = corners[i] - c;
            const double du = d[f.u], dv = d[f.v], dh = f.hSign * d[f.h];
            onAxis[i] = du == 0.0 && dv == 0.0;
            st[i].x = turnOf(du, dv);
            if (mapping == TextureMapping::Cylinder) {
                // h - h_min: x - min for +U, max - x for -U.
                const double lo = bounds.min[f.h], hiH = bounds.max[f.h], e = hiH - lo;
                const double x = corners[i][f.h];
                st[i].y = e > 0.0 ? (f.hSign > 0.0 ? x - lo : hiH - x) / e : 0.0;
            } else {
                st[i].y = atan2Deterministic(dh, std::sqrt(du * du + dv * dv)) / kPi + 0.5;
            }
        }
        // The seam: the short way round, then the axis corners from the others.
        double lo = 2.0, hi = -1.0;
        int off = 0;
        for (std::size_t i = 0; i < 3; ++i) {
            if (onAxis[i]) continue;
            lo = std::min(lo, st[i].x);
            hi = std::max(hi, st[i].x);
        }
        double sum = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            if (onAxis[i]) {
                ++off;
                continue;
            }
            if (hi - lo > 0.5 && st[i].x < 0.5) st[i].x += 1.0;
            sum += st[i].x;
        }
        for (std::size_t i = 0; i < 3; ++i)
            if (onAxis[i]) st[i].x = off < 3 ? sum / double(3 - off) : 0.0;
    }
    std::array<glm::vec2, 3> out{};
    for (std::size_t i = 0; i < 3; ++i)
        out[i] = {static_cast<float>(k * st[i].x), static_cast<float>(k * st[i].y)};
    return out;
}

namespace {

// One drawn vertex per triangle corner, with the mapping's coordinates.
Mesh generatedMesh(const Mesh& mesh, const glm::mat4& transform, TextureMapping mapping,
                   const Bounds& bounds, UpAxis up, float repeat) {
    Mesh out;
    const std::size_t n = mesh.indices.size() / 3 * 3;
    out.positions.reserve(n);
    out.normals.reserve(mesh.normals.empty() ? 0 : n);
    out.colors.reserve(mesh.colors.empty() ? 0 : n);
    out.texcoords.reserve(n);
    out.indices.reserve(n);
    const glm::dmat4 toWorld(transform);
    for (std::size_t i = 0; i < n; i += 3) {
        std::array<glm::dvec3, 3> corners;
        for (std::size_t j = 0; j < 3; ++j) {
            const std::uint32_t v = mesh.indices[i + j];
            corners[j] = glm::dvec3(toWorld * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
            out.positions.push_back(mesh.positions[v]);
            if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[v]);
            if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
            out.indices.push_back(static_cast<std::uint32_t>(i + j));
        }
        const std::array<glm::vec2, 3> st =
            generatedTexCoords(mapping, bounds, up, repeat, corners);
        out.texcoords.insert(out.texcoords.end(), st.begin(), st.end());
    }
    return out;
}

bool samePreparation(const ModelTextureResources& r, const ModelTexture& texture, UpAxis up) {
    return r.prepared.image == texture.image && r.prepared.mapping == texture.mapping &&
           r.prepared.repeat == texture.repeat && r.preparedUp == up;
}

} // namespace

void prepareModelTexture(ModelTextureResources& resources, const Scene& scene, const Bounds& bounds,
                         const ModelTexture& texture, UpAxis up) {
    if (texture.image.empty() && !modelTextureActive(resources)) return; // off, stays off
    if (samePreparation(resources, texture, up)) return;
    const std::uint64_t generation = resources.generation + 1;
    resources = ModelTextureResources{};
    resources.generation = generation;
    if (texture.image.empty()) return;

    ModelTextureResources next;
    next.texture = makeSceneTexture(readTextureImageFile(texture.image));
    next.mapping = texture.mapping.value_or(defaultPlanarMapping(bounds));
    const bool planar = next.mapping == TextureMapping::PlanarXY ||
                        next.mapping == TextureMapping::PlanarXZ ||
                        next.mapping == TextureMapping::PlanarYZ;
    const std::array<glm::vec4, 2> worldPlanes =
        planar ? planarTexGenPlanes(bounds, next.mapping, texture.repeat)
               : std::array<glm::vec4, 2>{};
    next.shapes.resize(scene.shapes.size());
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const Shape& shape = scene.shapes[i];
        if (shape.mesh >= scene.meshes.size()) continue;
        const Mesh& mesh = scene.meshes[shape.mesh];
        ShapeTextureMapping& m = next.shapes[i];
        if (!mesh.texcoords.empty()) {
            m.kind = ShapeTextureMapping::Kind::OwnCoords;
        } else if (planar) {
            m.kind = ShapeTextureMapping::Kind::TexGen;
            // g = p_world . x_world = p_world . (T x_object) = (p_world T) . x_object.
            for (std::size_t k = 0; k < 2; ++k)
                m.objectPlanes[k] = worldPlanes[k] * shape.transform;
        } else {
            m.kind = ShapeTextureMapping::Kind::Generated;
            m.generated = static_cast<std::uint32_t>(next.generatedMeshes.size());
            next.generatedMeshes.push_back(
                generatedMesh(mesh, shape.transform, next.mapping, bounds, up, texture.repeat));
        }
    }
    next.prepared = texture;
    next.preparedUp = up;
    next.generation = generation;
    resources = std::move(next);
}

void applyModelTexture(const ModelTextureResources& resources, const Scene& scene, std::size_t i,
                       PipelineState& state, VertexArrays& arrays,
                       std::span<const std::uint32_t>& indices) {
    if (i >= resources.shapes.size()) return;
    const ShapeTextureMapping& m = resources.shapes[i];
    if (m.kind == ShapeTextureMapping::Kind::None) return;
    TextureUnit& unit = state.texture;
    unit.enabled = true;
    unit.texture = &resources.texture;
    unit.sampler.wrapS = TextureWrap::Repeat;
    unit.sampler.wrapT = TextureWrap::Repeat;
    unit.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    unit.sampler.magFilter = TextureFilter::Linear;
    unit.envMode = TextureEnvMode::Modulate;
    state.textureMatrix = glm::mat4(1.0f);
    switch (m.kind) {
    case ShapeTextureMapping::Kind::OwnCoords: {
        const Shape& shape = scene.shapes[i];
        arrays.texCoords = scene.meshes[shape.mesh].texcoords;
        state.textureMatrix = shape.textureTransform;
        break;
    }
    case ShapeTextureMapping::Kind::TexGen:
        for (std::size_t k = 0; k < 2; ++k) {
            TexGen& gen = unit.texGen[k];
            gen.enabled = true;
            gen.mode = TexGenMode::ObjectLinear;
            gen.objectPlane = m.objectPlanes[k];
        }
        break;
    case ShapeTextureMapping::Kind::Generated: {
        const Mesh& mesh = resources.generatedMeshes[m.generated];
        arrays.positions = mesh.positions;
        arrays.normals = mesh.normals;
        arrays.colors = mesh.colors;
        arrays.texCoords = mesh.texcoords;
        indices = mesh.indices;
        break;
    }
    case ShapeTextureMapping::Kind::None:
        break;
    }
}

} // namespace facet
