// VRML 1.0 (specification 1.0c, 1996) node tree -> Scene. Properties (coordinates, normals,
// materials, bindings, shape hints, the matrix) are traversal state: a node changes the
// state for the nodes after it; Separator saves and restores all of it, TransformSeparator
// only the matrix (spec section "Traversal state" and each node's description).
#include "formats/vrml/vrml_build.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <tuple>

namespace facet::vrml {

namespace {

struct State1 {
    glm::mat4 matrix{1.0f};
    const Node* coords = nullptr;
    const Node* normals = nullptr;
    const Node* material = nullptr;
    std::string materialBinding = "OVERALL"; // DEFAULT is OVERALL for materials
    std::string normalBinding = "DEFAULT";   // DEFAULT: PER_VERTEX_INDEXED for IndexedFaceSet
    std::string vertexOrdering = "UNKNOWN_ORDERING";
    std::string shapeType = "UNKNOWN_SHAPE_TYPE";
    float creaseAngle = 0.5f;          // ShapeHints default, radians
    std::vector<std::uint32_t> lights; // lights in effect (Scene::lights, ascending)
    const Node* texture = nullptr;     // Texture2
    const Node* texCoords = nullptr;   // TextureCoordinate2
    glm::mat4 textureMatrix{1.0f};     // Texture2Transforms so far, composed like Transforms
};

// One value of a multi-valued VRML 1.0 Material: index clamped to the values given.
struct Material1 {
    std::vector<glm::vec3> ambient, diffuse, specular, emissive;
    std::vector<double> shininess, transparency;
};

template <class T>
T pick(const std::vector<T>& v, std::size_t i, T fallback) {
    if (v.empty()) return fallback;
    return v[std::min(i, v.size() - 1)];
}

struct Reader1 {
    Builder& b;
    // ..., textured, TextureCoordinate2 (textured face sets only).
    using MeshKey = std::tuple<const Node*, const Node*, const Node*, const Node*, std::string,
                               std::string, std::string, float, bool, const Node*>;
    std::map<MeshKey, std::optional<std::uint32_t>> meshes;
    std::map<const Node*, std::optional<std::uint32_t>> textures; // Texture2 -> texture

    Material1 materialValues(const Node* m) {
        Material1 out;
        if (!m) return out;
        out.ambient = getVec3List(b, *m, "ambientColor");
        out.diffuse = getVec3List(b, *m, "diffuseColor");
        out.specular = getVec3List(b, *m, "specularColor");
        out.emissive = getVec3List(b, *m, "emissiveColor");
        auto nums = getNumbers(*m, "shininess");
        out.shininess.assign(nums.begin(), nums.end());
        nums = getNumbers(*m, "transparency");
        out.transparency.assign(nums.begin(), nums.end());
        return out;
    }

    // Material i in GL terms. Defaults: ambient 0.2, diffuse 0.8, specular 0, emissive 0,
    // shininess 0.2 (GL exponent x128), transparency 0.
    SceneMaterial glMaterial(const Material1& m, std::size_t i, const Node* at) {
        SceneMaterial s;
        auto clamp01 = [&](glm::vec3 c) { return glm::clamp(c, glm::vec3(0), glm::vec3(1)); };
        float t = std::clamp(float(pick(m.transparency, i, 0.0)), 0.0f, 1.0f);
        s.ambient = glm::vec4(clamp01(pick(m.ambient, i, glm::vec3(0.2f))), 1.0f);
        s.diffuse = glm::vec4(clamp01(pick(m.diffuse, i, glm::vec3(0.8f))), 1.0f - t);
        s.specular = glm::vec4(clamp01(pick(m.specular, i, glm::vec3(0.0f))), 1.0f);
        s.emission = glm::vec4(clamp01(pick(m.emissive, i, glm::vec3(0.0f))), 1.0f);
        s.shininess = std::clamp(float(pick(m.shininess, i, 0.2)), 0.0f, 1.0f) * 128.0f;
        if (at) s.name = at->defName;
        return s;
    }

    void group(const Node& n, State1& state, int depth) {
        for (const NodePtr& c : n.children) traverse(c.get(), state, depth + 1);
    }

    void traverse(const Node* n, State1& state, int depth) {
        if (!n || depth > b.options.maxNestingDepth + 64) return;
        const std::string& t = n->type;
        if (t == "Separator" || t == "WWWAnchor") {
            State1 saved = state;
            group(*n, saved, depth);
        } else if (t == "TransformSeparator") {
            glm::mat4 saved = state.matrix;
            group(*n, state, depth);
            state.matrix = saved;
        } else if (t == "Group") {
            group(*n, state, depth);
        } else if (t == "Switch") {
            // whichChild -1: none, -3: all (SO_SWITCH_ALL, Inventor), else that child.
            int which = getInt(*n, "whichChild", -1);
            if (which == -3)
                group(*n, state, depth);
            else if (which >= 0 && std::size_t(which) < n->children.size())
                traverse(n->children[std::size_t(which)].get(), state, depth + 1);
        } else if (t == "LOD") {
            // range [], center 0 0 0; each child a level, read like a Separator. The level is
            // chosen for the viewer by formats/scene_view.h.
            if (n->children.empty()) return;
            SceneViewNode node;
            node.kind = SceneViewNode::Kind::Lod;
            node.center = getVec3(b, *n, "center", glm::vec3(0));
            for (double r : getNumbers(*n, "range")) node.range.push_back(float(r));
            node.levels = static_cast<std::uint32_t>(n->children.size());
            const std::uint32_t index = b.addViewNode(node, state.matrix);
            for (std::size_t i = 0; i < n->children.size(); ++i) {
                State1 saved = state;
                saved.matrix = glm::mat4(1.0f);
                Builder::ViewSaved view = b.enterView(index, static_cast<std::uint32_t>(i));
                traverse(n->children[i].get(), saved, depth + 1);
                b.leaveView(view);
            }
        } else if (t == "WWWInline") {
            std::string url = getWord(*n, "name", "");
            if (!url.empty()) {
                std::vector<std::uint32_t> outer = b.scopedLights;
                b.scopedLights = state.lights; // the inlined file is lit by the lights here
                addInline(b, {url}, state.matrix, *n);
                b.scopedLights = outer;
            }
        } else if (t == "Coordinate3") {
            state.coords = n;
        } else if (t == "Normal") {
            state.normals = n;
        } else if (t == "Material") {
            state.material = n;
        } else if (t == "MaterialBinding") {
            state.materialBinding = getWord(*n, "value", "DEFAULT");
            if (state.materialBinding == "DEFAULT") state.materialBinding = "OVERALL";
        } else if (t == "NormalBinding") {
            state.normalBinding = getWord(*n, "value", "DEFAULT");
        } else if (t == "ShapeHints") {
            state.vertexOrdering = getWord(*n, "vertexOrdering", "UNKNOWN_ORDERING");
            state.shapeType = getWord(*n, "shapeType", "UNKNOWN_SHAPE_TYPE");
            state.creaseAngle = getFloat(b, *n, "creaseAngle", 0.5f);
        } else if (t == "Texture2") {
            state.texture = n;
        } else if (t == "Texture2Transform") {
            state.textureMatrix = state.textureMatrix * vrml1Texture2Transform(b, *n);
        } else if (t == "TextureCoordinate2") {
            state.texCoords = n;
        } else if (t == "Transform") {
            // Translation T1, center T2, rotation R1, scaleOrientation R2, scaleFactor S:
            // T1 T2 R1 R2 S -R2 -T2 (the spec's equivalent node sequence).
            glm::vec3 T = getVec3(b, *n, "translation", glm::vec3(0));
            glm::vec3 C = getVec3(b, *n, "center", glm::vec3(0));
            glm::mat4 sr = rotationMatrix(getRotation(b, *n, "scaleOrientation", {0, 0, 1, 0}));
            state.matrix =
                state.matrix * glm::translate(glm::mat4(1.0f), T + C) *
                rotationMatrix(getRotation(b, *n, "rotation", {0, 0, 1, 0})) * sr *
                glm::scale(glm::mat4(1.0f), getVec3(b, *n, "scaleFactor", glm::vec3(1))) *
                glm::transpose(sr) * glm::translate(glm::mat4(1.0f), -C);
        } else if (t == "MatrixTransform") {
            // SFMatrix: 16 numbers, row-major with row vectors (translation in the last row),
            // which is exactly GL's column-major layout.
            std::span<const double> v = getNumbers(*n, "matrix");
            if (v.size() >= 16) {
                float f[16];
                for (int i = 0; i < 16; ++i) f[i] = float(v[std::size_t(i)]);
                state.matrix = state.matrix * glm::make_mat4(f);
            } else if (n->find("matrix")) {
                b.warn(*n, "MatrixTransform matrix needs 16 numbers: ignored");
            }
        } else if (t == "Translation") {
            state.matrix =
                glm::translate(state.matrix, getVec3(b, *n, "translation", glm::vec3(0)));
        } else if (t == "Rotation") {
            state.matrix =
                state.matrix * rotationMatrix(getRotation(b, *n, "rotation", {0, 0, 1, 0}));
        } else if (t == "Scale") {
            state.matrix = glm::scale(state.matrix, getVec3(b, *n, "scaleFactor", glm::vec3(1)));
        } else if (t == "IndexedFaceSet" || t == "Cube" || t == "Sphere" || t == "Cone" ||
                   t == "Cylinder") {
            shape(*n, state);
        } else if (t == "IndexedLineSet" || t == "PointSet") {
            lines(*n, state);
        } else if (t == "DirectionalLight" || t == "PointLight" || t == "SpotLight") {
            // Traversal state: lights what follows in the same separator (and below it).
            const glm::mat4 world = b.toWorld(state.matrix);
            SceneLight l;
            l.kind = t == "DirectionalLight" ? SceneLight::Kind::Directional
                     : t == "PointLight"     ? SceneLight::Kind::Point
                                             : SceneLight::Kind::Spot;
            l.on = getBool(b, *n, "on", true);
            l.intensity = getClamped(b, *n, "intensity", 1.0f, 0.0f, 1.0f);
            l.color = getColor(b, *n, "color", glm::vec3(1));
            l.direction = transformDirection(world, getVec3(b, *n, "direction", {0, 0, -1}));
            l.position = transformPoint(world, getVec3(b, *n, "location", {0, 0, 1}));
            l.radius = 0; // VRML 1.0 lights have no radius
            l.cutOffAngle = getFloat(b, *n, "cutOffAngle", 0.785398f);
            l.beamWidth = l.cutOffAngle;
            l.global = false;
            b.scene.lights.push_back(l);
            state.lights.push_back(static_cast<std::uint32_t>(b.scene.lights.size() - 1));
        } else if (t == "PerspectiveCamera" || t == "OrthographicCamera") {
            SceneViewpoint v;
            v.cameraToWorld =
                b.toWorld(state.matrix) *
                glm::translate(glm::mat4(1.0f), getVec3(b, *n, "position", {0, 0, 1})) *
                rotationMatrix(getRotation(b, *n, "orientation", {0, 0, 1, 0}));
            v.fieldOfView = getFloat(b, *n, "heightAngle", 0.785398f);
            v.description = n->defName;
            b.scene.viewpoints.push_back(v);
        }
        // Info, FontStyle, AsciiText, unknown nodes: nothing.
    }

    bool solid(const State1& s) const {
        return s.shapeType == "SOLID" && s.vertexOrdering != "UNKNOWN_ORDERING";
    }

    void shape(const Node& n, const State1& state) {
        const std::string& t = n.type;
        const bool faceSet = t == "IndexedFaceSet";
        const bool perMaterial = state.materialBinding != "OVERALL";
        std::optional<std::uint32_t> texture = textureOf(state.texture);
        const bool textured = texture.has_value();
        MeshKey key{&n,
                    faceSet ? state.coords : nullptr,
                    faceSet ? state.normals : nullptr,
                    faceSet && perMaterial ? state.material : nullptr,
                    faceSet ? state.materialBinding : "",
                    faceSet ? state.normalBinding : "",
                    faceSet ? state.vertexOrdering : "",
                    faceSet ? state.creaseAngle : 0.0f,
                    textured,
                    faceSet && textured ? state.texCoords : nullptr};
        auto it = meshes.find(key);
        if (it == meshes.end()) it = meshes.emplace(key, mesh(n, state, textured)).first;
        if (!it->second || !b.takeShape(n)) return;
        Shape s;
        s.mesh = *it->second;
        b.placeShape(s, state.matrix, state.lights);
        if (textured && !b.scene.meshes[s.mesh].texcoords.empty()) {
            s.texture = texture;
            s.textureTransform = state.textureMatrix;
        }
        s.material = b.addMaterial(glMaterial(materialValues(state.material), 0, state.material));
        s.solid = faceSet ? solid(state) : true;
        b.scene.shapes.push_back(s);
    }

    // The current Texture2, one lookup per node (Texture2 {} turns texturing off).
    std::optional<std::uint32_t> textureOf(const Node* texture2) {
        if (!texture2) return std::nullopt;
        auto it = textures.find(texture2);
        if (it == textures.end()) it = textures.emplace(texture2, vrml1Texture(b, *texture2)).first;
        return it->second;
    }

    // Cone/Cylinder parts: an SFBitMask (single word or ( A | B )); default ALL.
    static bool hasPart(const Node& n, const char* part) {
        const Value* v = n.find("parts");
        if (!v || v->words.empty()) return true;
        for (const std::string& w : v->words)
            if (w == "ALL" || w == part) return true;
        return false;
    }

    // textured: the mesh carries texture coordinates (each primitive's own mapping).
    std::optional<std::uint32_t> mesh(const Node& n, const State1& state, bool textured) {
        const int seg = std::max(3, b.options.circleSegments);
        const std::string& t = n.type;
        if (t == "Cube") // width 2 height 2 depth 2
            return b.addMesh(
                boxMesh(glm::max(glm::vec3(getFloat(b, n, "width", 2), getFloat(b, n, "height", 2),
                                           getFloat(b, n, "depth", 2)),
                                 glm::vec3(0)),
                        textured));
        if (t == "Sphere")
            return b.addMesh(soupToMesh(sphereSoup(getFloat(b, n, "radius", 1), seg), textured));
        if (t == "Cone") // parts ALL (SIDES, BOTTOM), bottomRadius 1, height 2
            return b.addMesh(
                soupToMesh(coneSoup(getFloat(b, n, "bottomRadius", 1), getFloat(b, n, "height", 2),
                                    hasPart(n, "SIDES"), hasPart(n, "BOTTOM"), seg),
                           textured));
        if (t == "Cylinder") // parts ALL (SIDES, TOP, BOTTOM), radius 1, height 2
            return b.addMesh(soupToMesh(
                cylinderSoup(getFloat(b, n, "radius", 1), getFloat(b, n, "height", 2),
                             hasPart(n, "SIDES"), hasPart(n, "TOP"), hasPart(n, "BOTTOM"), seg),
                textured));
        return b.addMesh(faceSet(n, state, textured));
    }

    // IndexedFaceSet with the current coordinates, normals, materials and bindings.
    Mesh faceSet(const Node& n, const State1& state, bool textured) {
        std::vector<glm::vec3> points;
        if (state.coords) points = getVec3List(b, *state.coords, "point");
        std::span<const double> coordIndex = getNumbers(n, "coordIndex");
        const bool ccw = state.vertexOrdering != "CLOCKWISE";
        Triangulation tri = triangulateFaces(points, coordIndex, ccw, true);
        warnDroppedFaces(b, n, tri, points.size(), "Coordinate3");
        // Running vertex number of each corner (PER_VERTEX, not indexed): corners that are
        // not -1, counted in order.
        std::vector<std::uint32_t> vertexNumber(coordIndex.size(), 0);
        for (std::size_t i = 0, count = 0; i < coordIndex.size(); ++i) {
            vertexNumber[i] = static_cast<std::uint32_t>(count);
            if (coordIndex[i] != -1.0) ++count;
        }
        // Which value (material or normal) a triangle corner k takes under a binding.
        auto bound = [&](const std::string& binding, std::span<const double> index,
                         std::size_t k) -> long long {
            std::uint32_t corner = tri.corners[k];
            std::uint32_t face = tri.faces[k / 3];
            if (binding == "OVERALL") return 0;
            if (binding == "PER_PART" || binding == "PER_FACE") return face;
            if (binding == "PER_PART_INDEXED" || binding == "PER_FACE_INDEXED")
                return indexAt(index, face);
            if (binding == "PER_VERTEX") return vertexNumber[corner];
            // PER_VERTEX_INDEXED (and DEFAULT for normals): the index list, or coordIndex when
            // it is empty / the default [-1].
            if (index.empty() || (index.size() == 1 && index[0] == -1.0))
                return indexAt(coordIndex, corner);
            return indexAt(index, corner);
        };
        std::vector<glm::vec3> cornerNormals;
        if (state.normals) {
            std::vector<glm::vec3> normals = getVec3List(b, *state.normals, "vector");
            if (!normals.empty()) {
                std::span<const double> normalIndex = getNumbers(n, "normalIndex");
                cornerNormals.resize(tri.corners.size());
                std::size_t bad = 0;
                for (std::size_t k = 0; k < tri.corners.size(); ++k) {
                    long long i = bound(state.normalBinding, normalIndex, k);
                    if (i >= 0 && std::size_t(i) < normals.size())
                        cornerNormals[k] = normals[std::size_t(i)];
                    else
                        ++bad;
                }
                if (bad > 0)
                    b.warn(n, std::to_string(bad) + " corner(s) have no valid normal under " +
                                  state.normalBinding + ": computed ones used there");
            }
        }
        std::vector<glm::u8vec4> cornerColors;
        if (state.materialBinding != "OVERALL" && state.material) {
            Material1 m = materialValues(state.material);
            std::span<const double> materialIndex = getNumbers(n, "materialIndex");
            cornerColors.resize(tri.corners.size());
            std::size_t bad = 0;
            const std::size_t count = std::max<std::size_t>(m.diffuse.size(), 1);
            for (std::size_t k = 0; k < tri.corners.size(); ++k) {
                long long i = bound(state.materialBinding, materialIndex, k);
                if (i < 0 || std::size_t(i) >= count) {
                    ++bad;
                    i = 0;
                }
                glm::vec3 d = pick(m.diffuse, std::size_t(i), glm::vec3(0.8f));
                float alpha =
                    1.0f - std::clamp(float(pick(m.transparency, std::size_t(i), 0.0)), 0.0f, 1.0f);
                cornerColors[k] = toColor8(d, alpha);
            }
            if (bad > 0)
                b.warn(n, std::to_string(bad) + " corner(s) have no valid material under " +
                              state.materialBinding + ": the first one used there");
        }
        // Texture coordinates: the current TextureCoordinate2 through textureCoordIndex; when
        // the file gives no indices (the default [-1]) or no coordinates, the bounding-box
        // mapping ("no texture coordinates are specified", VRML 1.0 IndexedFaceSet).
        std::vector<glm::vec2> cornerTexCoords;
        if (textured) {
            std::span<const double> texIndex = getNumbers(n, "textureCoordIndex");
            const bool indexed =
                !texIndex.empty() && !(texIndex.size() == 1 && texIndex[0] == -1.0);
            std::vector<glm::vec2> texCoords;
            if (indexed && state.texCoords) texCoords = getVec2List(b, *state.texCoords, "point");
            cornerTexCoords =
                faceSetTexCoords(b, n, "textureCoordIndex", points, coordIndex, tri,
                                 indexed && state.texCoords ? &texCoords : nullptr, texIndex);
        }
        return faceSetMesh(points, coordIndex, tri, cornerNormals, cornerColors,
                           std::max(0.0f, state.creaseAngle) * float(180.0 / 3.14159265358979),
                           cornerTexCoords);
    }

    void lines(const Node& n, const State1& state) {
        std::vector<glm::vec3> points;
        if (state.coords) points = getVec3List(b, *state.coords, "point");
        SceneLines l;
        l.transform = b.toWorld(state.matrix);
        l.material = b.addMaterial(glMaterial(materialValues(state.material), 0, state.material));
        if (n.type == "PointSet") {
            // startIndex 0, numPoints -1 (all from startIndex).
            l.points = true;
            int start = std::max(0, getInt(n, "startIndex", 0));
            int count = getInt(n, "numPoints", -1);
            for (std::size_t i = std::size_t(start); i < points.size(); ++i) {
                if (count >= 0 && i - std::size_t(start) >= std::size_t(count)) break;
                l.positions.push_back(points[i]);
            }
        } else {
            std::span<const double> coordIndex = getNumbers(n, "coordIndex");
            long long previous = -1;
            for (double d : coordIndex) {
                if (!(d >= 0 && d < double(points.size()))) {
                    previous = -1;
                    continue;
                }
                if (previous >= 0) {
                    auto base = static_cast<std::uint32_t>(l.positions.size());
                    l.positions.push_back(points[std::size_t(previous)]);
                    l.positions.push_back(points[std::size_t(d)]);
                    l.indices.insert(l.indices.end(), {base, base + 1});
                }
                previous = static_cast<long long>(d);
            }
        }
        if (!l.positions.empty() && b.takeShape(n)) b.scene.lines.push_back(std::move(l));
    }
};

} // namespace

void buildVrml1(Builder& b, const std::vector<NodePtr>& roots, const glm::mat4& matrix) {
    Reader1 reader{b, {}, {}};
    State1 state;
    state.matrix = matrix;
    state.lights = b.scopedLights;
    for (const NodePtr& n : roots) reader.traverse(n.get(), state, 0);
}

} // namespace facet::vrml
