// VRML97 (ISO/IEC 14772-1:1997) node tree -> Scene. Node semantics from chapter 6 of the
// standard; section numbers beside each node.
#include "formats/io/file_io.h"
#include "formats/position_welder.h"
#include "formats/vrml/vrml_build.h"
#include "formats/vrml/vrml_extrusion.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

namespace facet::vrml {

namespace {

struct Reader2 {
    Builder& b;
    std::map<const Node*, std::optional<std::uint32_t>> meshes;    // geometry -> mesh
    std::map<const Node*, std::optional<std::uint32_t>> materials; // appearance -> material
    std::map<const Node*, SceneLines> lineTemplates;
    bool haveNavigation = false;
    // Textured uses of a geometry get their own mesh, with texture coordinates.
    std::map<const Node*, std::optional<std::uint32_t>> texturedMeshes;
    std::map<const Node*, std::optional<std::uint32_t>> textures; // texture node -> texture

    void children(const Node& n, const glm::mat4& m, int depth) {
        group(getNodes(n, "children"), m, depth);
    }

    // The nodes of one group. 6.16: a DirectionalLight lights its siblings and their
    // descendants wherever it stands among them, so the group's lights come first.
    void group(const std::vector<NodePtr>& nodes, const glm::mat4& m, int depth) {
        const std::size_t outer = b.scopedLights.size();
        for (const NodePtr& c : nodes)
            if (c && c->type == "DirectionalLight") b.scopedLights.push_back(light(*c, m));
        for (const NodePtr& c : nodes)
            if (!c || c->type != "DirectionalLight") traverse(c.get(), m, depth + 1);
        b.scopedLights.resize(outer);
    }

    void traverse(const Node* n, const glm::mat4& m, int depth) {
        if (!n || depth > b.options.maxNestingDepth + 64) return;
        const std::string& t = n->type;
        if (t == "Transform") {
            // 6.52: P' = T x C x R x SR x S x -SR x -C x P
            glm::vec3 T = getVec3(b, *n, "translation", glm::vec3(0));
            glm::vec3 C = getVec3(b, *n, "center", glm::vec3(0));
            glm::vec4 R = getRotation(b, *n, "rotation", {0, 0, 1, 0});
            glm::vec3 S = getVec3(b, *n, "scale", glm::vec3(1));
            glm::vec4 SR = getRotation(b, *n, "scaleOrientation", {0, 0, 1, 0});
            glm::mat4 sr = rotationMatrix(SR);
            glm::mat4 local = glm::translate(glm::mat4(1.0f), T) *
                              glm::translate(glm::mat4(1.0f), C) * rotationMatrix(R) * sr *
                              glm::scale(glm::mat4(1.0f), S) * glm::transpose(sr) *
                              glm::translate(glm::mat4(1.0f), -C);
            children(*n, m * local, depth);
        } else if (t == "Group" || t == "Collision" || t == "Anchor") {
            // 6.20, 6.8, 6.2: grouping; Collision's proxy is never drawn.
            children(*n, m, depth);
        } else if (t == "Billboard") {
            // 6.6: axisOfRotation 0 1 0; turned for the viewer by formats/scene_view.h.
            SceneViewNode node;
            node.kind = SceneViewNode::Kind::Billboard;
            node.axisOfRotation = getVec3(b, *n, "axisOfRotation", {0, 1, 0});
            Builder::ViewSaved saved = b.enterView(b.addViewNode(node, m), 0);
            children(*n, glm::mat4(1.0f), depth);
            b.leaveView(saved);
        } else if (t == "Switch") {
            // 6.46: whichChoice < 0 or >= the number of choices: nothing is drawn.
            std::vector<NodePtr> choice = getNodes(*n, "choice");
            int which = getInt(*n, "whichChoice", -1);
            if (which >= 0 && std::size_t(which) < choice.size())
                traverse(choice[std::size_t(which)].get(), m, depth + 1);
        } else if (t == "LOD") {
            // 6.26: center 0 0 0, range []; the level is chosen for the viewer by
            // formats/scene_view.h, so every level is read.
            lod(*n, getNodes(*n, "level"), m, depth);
        } else if (t == "Inline") {
            const Value* url = n->find("url");
            if (url && !url->strings.empty()) addInline(b, url->strings, m, *n);
        } else if (t == "Shape") {
            shape(*n, m);
        } else if (t == "DirectionalLight" || t == "PointLight" || t == "SpotLight") {
            light(*n, m);
        } else if (t == "Viewpoint") {
            // 6.53: position 0 0 10, orientation 0 0 1 0, fieldOfView pi/4.
            SceneViewpoint v;
            v.description = getWord(*n, "description", "");
            glm::vec3 position = getVec3(b, *n, "position", {0, 0, 10});
            glm::vec4 orientation = getRotation(b, *n, "orientation", {0, 0, 1, 0});
            v.cameraToWorld = b.toWorld(m) * glm::translate(glm::mat4(1.0f), position) *
                              rotationMatrix(orientation);
            v.fieldOfView = getClamped(b, *n, "fieldOfView", 0.785398f, 1e-6f, 3.141592f);
            b.scene.viewpoints.push_back(v);
        } else if (t == "NavigationInfo") {
            // 6.29: the first one is bound; headlight TRUE.
            if (!haveNavigation) {
                haveNavigation = true;
                b.scene.headlight = getBool(b, *n, "headlight", true);
                // avatarSize [0.25, 1.6, 0.75]: width, eye height, step height.
                std::span<const double> avatar = getNumbers(*n, "avatarSize");
                if (avatar.size() >= 2 && std::isfinite(avatar[1]) && avatar[1] > 0)
                    b.scene.avatarHeight = static_cast<float>(avatar[1]);
            }
        } else if (t == "Background") {
            // 6.5: skyColor default 0 0 0; the first one is bound.
            if (!b.scene.background) b.scene.background = getColor(b, *n, "skyColor", glm::vec3(0));
        } else if (t == "Fog") {
            // 6.19: color 1 1 1, fogType "LINEAR", visibilityRange 0 (no fog).
            if (!b.scene.fog) {
                SceneFog f;
                f.color = getColor(b, *n, "color", glm::vec3(1));
                f.exponential = getWord(*n, "fogType", "LINEAR") == "EXPONENTIAL";
                f.visibilityRange = getFloat(b, *n, "visibilityRange", 0.0f);
                if (f.visibilityRange < 0) f.visibilityRange = 0;
                b.scene.fog = f;
            }
        }
        // Everything else (sensors, interpolators, Script, WorldInfo, Sound, ...) draws
        // nothing; unknown types were reported by the parser.
    }

    void lod(const Node& n, const std::vector<NodePtr>& levels, const glm::mat4& m, int depth) {
        if (levels.empty()) return;
        SceneViewNode node;
        node.kind = SceneViewNode::Kind::Lod;
        node.center = getVec3(b, n, "center", glm::vec3(0));
        for (double r : getNumbers(n, "range")) node.range.push_back(float(r));
        node.levels = static_cast<std::uint32_t>(levels.size());
        for (std::size_t i = 1; i < node.range.size(); ++i)
            if (!(node.range[i] > node.range[i - 1])) {
                warnAt(n, "range",
                       "LOD range is not increasing: the level shown at some distances is "
                       "undefined (levels taken in list order)");
                break;
            }
        if (!node.range.empty() && levels.size() > node.range.size() + 1)
            warnAt(n, "range",
                   "LOD has " + std::to_string(levels.size()) + " levels for " +
                       std::to_string(node.range.size()) + " range values: levels past " +
                       std::to_string(node.range.size() + 1) + " are never shown");
        const std::uint32_t index = b.addViewNode(node, m);
        for (std::size_t i = 0; i < levels.size(); ++i) {
            Builder::ViewSaved saved = b.enterView(index, static_cast<std::uint32_t>(i));
            traverse(levels[i].get(), glm::mat4(1.0f), depth + 1);
            b.leaveView(saved);
        }
    }

    std::uint32_t light(const Node& n, const glm::mat4& local) {
        const glm::mat4 m = b.toWorld(local);
        // 6.16 DirectionalLight, 6.37 PointLight, 6.45 SpotLight.
        SceneLight l;
        l.kind = n.type == "DirectionalLight" ? SceneLight::Kind::Directional
                 : n.type == "PointLight"     ? SceneLight::Kind::Point
                                              : SceneLight::Kind::Spot;
        l.ambientIntensity = getClamped(b, n, "ambientIntensity", 0.0f, 0.0f, 1.0f);
        l.color = getColor(b, n, "color", glm::vec3(1));
        l.intensity = getClamped(b, n, "intensity", 1.0f, 0.0f, 1.0f);
        l.on = getBool(b, n, "on", true);
        l.direction = transformDirection(m, getVec3(b, n, "direction", {0, 0, -1}));
        l.position = transformPoint(m, getVec3(b, n, "location", glm::vec3(0)));
        l.attenuation = getVec3(b, n, "attenuation", {1, 0, 0});
        l.radius = getFloat(b, n, "radius", 100.0f);
        l.beamWidth = getClamped(b, n, "beamWidth", 1.570796f, 0.0f, 1.570796f);
        l.cutOffAngle = getClamped(b, n, "cutOffAngle", 0.785398f, 0.0f, 1.570796f);
        l.global = l.kind != SceneLight::Kind::Directional;
        b.scene.lights.push_back(l);
        return static_cast<std::uint32_t>(b.scene.lights.size() - 1);
    }

    std::optional<std::uint32_t> material(const Node* appearance) {
        auto it = materials.find(appearance);
        if (it != materials.end()) return it->second;
        const Node* mat = appearance ? getNode(*appearance, "material") : nullptr;
        SceneMaterial sm;
        if (mat && mat->type == "Material") {
            // 6.27: ambientIntensity 0.2, diffuseColor 0.8, emissiveColor 0, shininess 0.2,
            // specularColor 0, transparency 0. GL: ambient = ambientIntensity * diffuse,
            // shininess exponent = shininess * 128, alpha = 1 - transparency.
            glm::vec3 diffuse = getColor(b, *mat, "diffuseColor", glm::vec3(0.8f));
            float ambient = getClamped(b, *mat, "ambientIntensity", 0.2f, 0.0f, 1.0f);
            float alpha = 1.0f - getClamped(b, *mat, "transparency", 0.0f, 0.0f, 1.0f);
            sm.name = mat->defName;
            sm.diffuse = glm::vec4(diffuse, alpha);
            sm.ambient = glm::vec4(diffuse * ambient, 1.0f);
            sm.ambientIntensity = ambient;
            sm.specular = glm::vec4(getColor(b, *mat, "specularColor", glm::vec3(0)), 1.0f);
            sm.emission = glm::vec4(getColor(b, *mat, "emissiveColor", glm::vec3(0)), 1.0f);
            sm.shininess = getClamped(b, *mat, "shininess", 0.2f, 0.0f, 1.0f) * 128.0f;
        } else {
            // 4.14.2 / 6.3: no Material: lighting off, the object is white (or its colours).
            sm.name = "unlit";
            sm.diffuse = glm::vec4(1.0f);
            sm.ambient = glm::vec4(0, 0, 0, 1);
            sm.lit = false;
        }
        std::optional<std::uint32_t> index = b.addMaterial(sm);
        materials[appearance] = index;
        return index;
    }

    void shape(const Node& n, const glm::mat4& m) {
        // 6.41 Shape.
        const Node* geometry = getNode(n, "geometry");
        if (!geometry) return;
        const Node* appearance = getNode(n, "appearance");
        const std::string& g = geometry->type;
        if (g == "IndexedLineSet" || g == "PointSet") {
            auto it = lineTemplates.find(geometry);
            if (it == lineTemplates.end())
                it = lineTemplates.emplace(geometry, lines(*geometry)).first;
            if (it->second.positions.empty() || !b.takeShape(n)) return;
            SceneLines l = it->second;
            l.transform = b.toWorld(m);
            l.material = material(appearance);
            b.scene.lines.push_back(std::move(l));
            return;
        }
        std::optional<std::uint32_t> texture = textureOf(appearance);
        auto& cache = texture ? texturedMeshes : meshes;
        auto it = cache.find(geometry);
        if (it == cache.end())
            it = cache.emplace(geometry, mesh(*geometry, texture.has_value())).first;
        if (!it->second || !b.takeShape(n)) return;
        Shape s;
        s.mesh = *it->second;
        s.material = material(appearance);
        b.placeShape(s, m, b.scopedLights);
        // A geometry whose mesh has no texture coordinates (Text, once it is drawn) stays
        // untextured.
        if (texture && !b.scene.meshes[s.mesh].texcoords.empty()) {
            s.texture = texture;
            if (const Node* tt = getNode(*appearance, "textureTransform"))
                if (tt->type == "TextureTransform")
                    s.textureTransform = vrml97TextureTransform(b, *tt);
        }
        s.solid = g == "IndexedFaceSet" || g == "ElevationGrid" || g == "Extrusion"
                      ? getBool(b, *geometry, "solid", true)
                      : true;
        b.scene.shapes.push_back(s);
    }

    // 6.3 Appearance.texture, one lookup per texture node.
    std::optional<std::uint32_t> textureOf(const Node* appearance) {
        const Node* tex = appearance ? getNode(*appearance, "texture") : nullptr;
        if (!tex) return std::nullopt;
        auto it = textures.find(tex);
        if (it == textures.end()) it = textures.emplace(tex, vrml97Texture(b, *tex)).first;
        return it->second;
    }

    // textured: the mesh carries texture coordinates.
    std::optional<std::uint32_t> mesh(const Node& g, bool textured) {
        const int seg = std::max(3, b.options.circleSegments);
        if (g.type == "IndexedFaceSet") return b.addMesh(faceSet(g, textured));
        if (g.type == "Box") {
            // 6.4: size 2 2 2.
            glm::vec3 size = getVec3(b, g, "size", glm::vec3(2));
            return b.addMesh(boxMesh(glm::max(size, glm::vec3(0)), textured));
        }
        if (g.type == "Sphere") // 6.44: radius 1.
            return b.addMesh(soupToMesh(sphereSoup(getFloat(b, g, "radius", 1.0f), seg), textured));
        if (g.type == "Cone") // 6.11: bottomRadius 1, height 2, side TRUE, bottom TRUE.
            return b.addMesh(soupToMesh(
                coneSoup(getFloat(b, g, "bottomRadius", 1.0f), getFloat(b, g, "height", 2.0f),
                         getBool(b, g, "side", true), getBool(b, g, "bottom", true), seg),
                textured));
        if (g.type == "Cylinder") // 6.12: radius 1, height 2, bottom side top TRUE.
            return b.addMesh(soupToMesh(
                cylinderSoup(getFloat(b, g, "radius", 1.0f), getFloat(b, g, "height", 2.0f),
                             getBool(b, g, "side", true), getBool(b, g, "top", true),
                             getBool(b, g, "bottom", true), seg),
                textured));
        if (g.type == "ElevationGrid") return b.addMesh(elevationGrid(g, textured));
        if (g.type == "Extrusion") return b.addMesh(extrusion(g, textured));
        if (g.type == "Text") {
            b.warn(g, g.type + " is not supported yet: not drawn");
            return std::nullopt;
        }
        if (!g.type.empty()) b.warn(g, "'" + g.type + "' is not a geometry node: not drawn");
        return std::nullopt;
    }

    std::vector<glm::u8vec4> colorList(const Node* colorNode) {
        std::vector<glm::u8vec4> out;
        if (!colorNode) return out;
        for (glm::vec3 c : getVec3List(b, *colorNode, "color")) out.push_back(toColor8(c));
        return out;
    }

    // 6.23 IndexedFaceSet.
    Mesh faceSet(const Node& g, bool textured) {
        std::vector<glm::vec3> points;
        if (const Node* coord = getNode(g, "coord")) points = getVec3List(b, *coord, "point");
        std::span<const double> coordIndex = getNumbers(g, "coordIndex");
        const bool ccw = getBool(b, g, "ccw", true);
        Triangulation tri =
            triangulateFaces(points, coordIndex, ccw, getBool(b, g, "convex", true));
        warnDroppedFaces(b, g, tri, points.size());
        // Which value (normal or colour) triangle corner k takes: per vertex through `index`
        // (or coordIndex when it is empty), per face through `index` (or in face order).
        auto valueIndex = [&](bool perVertex, std::span<const double> index,
                              std::size_t k) -> long long {
            if (perVertex) return indexAt(index.empty() ? coordIndex : index, tri.corners[k]);
            const std::uint32_t face = tri.faces[k / 3];
            return index.empty() ? face : indexAt(index, face);
        };
        // Every corner's value from `values`; `missing` where the index is out of range,
        // counted in `bad`.
        auto perCorner = [&](const auto& values, bool perVertex, std::span<const double> index,
                             auto missing, std::size_t& bad) {
            std::vector<decltype(missing)> result;
            reserveHuge(result, tri.corners.size());
            result.assign(tri.corners.size(), missing);
            for (std::size_t k = 0; k < tri.corners.size(); ++k) {
                long long i = valueIndex(perVertex, index, k);
                if (i >= 0 && std::size_t(i) < values.size())
                    result[k] = values[std::size_t(i)];
                else
                    ++bad;
            }
            return result;
        };
        // A warning at the index field (or coordIndex, or the node) for `bad` corners.
        auto warnAtIndex = [&](const char* indexField, const std::string& message) {
            const Value* v = g.find(indexField);
            if (!v) v = g.find("coordIndex");
            b.warn(v ? v->line : g.line, v ? v->column : g.column, message);
        };

        // Normals: per vertex through normalIndex (or coordIndex), per face through
        // normalIndex (or in order). Without a Normal node: creaseAngle.
        std::vector<glm::vec3> cornerNormals;
        if (const Node* normalNode = getNode(g, "normal")) {
            std::vector<glm::vec3> normals = getVec3List(b, *normalNode, "vector");
            std::span<const double> normalIndex = getNumbers(g, "normalIndex");
            const bool perVertex = getBool(b, g, "normalPerVertex", true);
            std::size_t bad = 0;
            cornerNormals = perCorner(normals, perVertex, normalIndex, glm::vec3(0.0f), bad);
            if (bad > 0)
                warnAtIndex("normalIndex", std::to_string(bad) +
                                               " corner(s) have no valid normal (normalIndex or "
                                               "Normal too short): computed ones used there");
        }
        std::vector<glm::u8vec4> cornerColors;
        if (const Node* colorNode = getNode(g, "color")) {
            std::vector<glm::u8vec4> colors = colorList(colorNode);
            std::span<const double> colorIndex = getNumbers(g, "colorIndex");
            const bool perVertex = getBool(b, g, "colorPerVertex", true);
            std::size_t bad = 0;
            cornerColors = perCorner(colors, perVertex, colorIndex, glm::u8vec4(255), bad);
            if (bad > 0)
                warnAtIndex("colorIndex",
                            std::to_string(bad) +
                                " corner(s) have no valid colour (colorIndex or Color too short): "
                                "white used there");
        }
        // Texture coordinates: texCoord through texCoordIndex (or coordIndex); without a
        // TextureCoordinate node the bounding-box mapping.
        std::vector<glm::vec2> cornerTexCoords;
        if (textured) {
            std::vector<glm::vec2> texCoords;
            const Node* texCoord = getNode(g, "texCoord");
            if (texCoord) texCoords = getVec2List(b, *texCoord, "point");
            cornerTexCoords =
                faceSetTexCoords(b, g, "texCoordIndex", points, coordIndex, tri,
                                 texCoord ? &texCoords : nullptr, getNumbers(g, "texCoordIndex"));
        }
        // creaseAngle in radians, default 0 (flat).
        return faceSetMesh(points, coordIndex, tri, cornerNormals, cornerColors,
                           getClamped(b, g, "creaseAngle", 0.0f, 0.0f, 1e9f) *
                               float(180.0 / 3.14159265358979),
                           cornerTexCoords);
    }

    // 6.18 ElevationGrid: heights on an xDimension x zDimension grid in the y = 0 plane.
    Mesh elevationGrid(const Node& g, bool textured) {
        const int nx = getInt(g, "xDimension", 0), nz = getInt(g, "zDimension", 0);
        const float dx = getFloat(b, g, "xSpacing", 1.0f), dz = getFloat(b, g, "zSpacing", 1.0f);
        std::span<const double> height = getNumbers(g, "height");
        if (nx < 2 || nz < 2) return {};
        if (height.size() < std::size_t(nx) * std::size_t(nz)) {
            b.warn(g, "ElevationGrid height has " + std::to_string(height.size()) +
                          " values, needs xDimension * zDimension = " +
                          std::to_string(std::size_t(nx) * std::size_t(nz)) + ": not drawn");
            return {};
        }
        std::vector<glm::vec3> points;
        for (int z = 0; z < nz; ++z)
            for (int x = 0; x < nx; ++x)
                points.emplace_back(float(x) * dx, float(height[std::size_t(z * nx + x)]),
                                    float(z) * dz);
        // Quads (x, z), (x, z+1), (x+1, z+1), (x+1, z): counter-clockwise seen from +y.
        for (const glm::vec3& p : points)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                b.warn(g,
                       "ElevationGrid point not finite (height or spacing too large): not drawn");
                return {};
            }
        std::vector<std::uint32_t> indices;
        const bool ccw = getBool(b, g, "ccw", true);
        for (int z = 0; z + 1 < nz; ++z)
            for (int x = 0; x + 1 < nx; ++x) {
                auto at = [&](int i, int k) { return std::uint32_t(k * nx + i); };
                std::uint32_t q[4] = {at(x, z), at(x, z + 1), at(x + 1, z + 1), at(x + 1, z)};
                if (!ccw) std::swap(q[1], q[3]);
                indices.insert(indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
            }
        // 6.17: texCoord, one per grid point, else s = x / ((xDimension - 1) xSpacing) and
        // t = z / ((zDimension - 1) zSpacing).
        std::vector<glm::vec2> cornerTexCoords;
        if (textured) {
            const Node* texCoord = getNode(g, "texCoord");
            std::vector<glm::vec2> given;
            if (texCoord) given = getVec2List(b, *texCoord, "point");
            if (texCoord && given.size() < points.size())
                b.warn(*texCoord, "TextureCoordinate of ElevationGrid has " +
                                      std::to_string(given.size()) + " points, needs " +
                                      std::to_string(points.size()) + ": the default mapping used");
            const bool useGiven = texCoord && given.size() >= points.size();
            cornerTexCoords.reserve(indices.size());
            for (std::uint32_t i : indices)
                cornerTexCoords.push_back(
                    useGiven ? given[i]
                             : glm::vec2(float(double(i % std::uint32_t(nx)) / double(nx - 1)),
                                         float(double(i / std::uint32_t(nx)) / double(nz - 1))));
        }
        PositionWelder welder(points.size());
        for (std::uint32_t& i : indices) i = welder.add(points[i]);
        MeshBuildInput in;
        in.positions = welder.positions;
        in.indices = indices;
        in.cornerTexCoords = cornerTexCoords;
        in.creaseAngleDegrees =
            getClamped(b, g, "creaseAngle", 0.0f, 0.0f, 1e9f) * float(180.0 / 3.14159265358979);
        Mesh mesh = buildDisplayMesh(in);
        // Each grid cell is a quad cut along q0-q2: that edge is the last of its first triangle
        // and the first of its second (Mesh::polygonEdges).
        mesh.polygonEdges.resize(mesh.triangleCount());
        for (std::size_t t = 0; t < mesh.polygonEdges.size(); ++t)
            mesh.polygonEdges[t] = t % 2 == 0 ? 0b011 : 0b110;
        return mesh;
    }

    // 6.18 Extrusion (geometry in formats/vrml/vrml_extrusion.h).
    Mesh extrusion(const Node& g, bool textured) {
        ExtrusionFields f;
        auto tuples = [&](const char* field, std::size_t width) {
            std::span<const double> v = getNumbers(g, field);
            if (v.size() % width != 0)
                warnAt(g, field,
                       std::string(field) + " of Extrusion has " + std::to_string(v.size()) +
                           " numbers, not a multiple of " + std::to_string(width) +
                           ": the last incomplete value ignored");
            return v.first(v.size() - v.size() % width);
        };
        if (g.find("spine")) f.spine = getVec3List(b, g, "spine");
        auto vec2s = [&](const char* field, std::vector<glm::vec2>& out) {
            if (!g.find(field)) return;
            std::span<const double> v = tuples(field, 2);
            out.clear();
            for (std::size_t i = 0; i + 1 < v.size(); i += 2)
                out.emplace_back(float(v[i]), float(v[i + 1]));
        };
        vec2s("crossSection", f.crossSection);
        vec2s("scale", f.scale);
        if (g.find("orientation")) {
            std::span<const double> v = tuples("orientation", 4);
            f.orientation.clear();
            for (std::size_t i = 0; i + 3 < v.size(); i += 4)
                f.orientation.emplace_back(float(v[i]), float(v[i + 1]), float(v[i + 2]),
                                           float(v[i + 3]));
        }
        f.beginCap = getBool(b, g, "beginCap", true);
        f.endCap = getBool(b, g, "endCap", true);
        f.ccw = getBool(b, g, "ccw", true);
        f.convex = getBool(b, g, "convex", true);
        f.creaseAngleRadians = getClamped(b, g, "creaseAngle", 0.0f, 0.0f, 1e9f);
        if (f.spine.size() < 2 || f.crossSection.size() < 2) {
            b.warn(g, "Extrusion needs 2 or more spine and crossSection points, has " +
                          std::to_string(f.spine.size()) + " and " +
                          std::to_string(f.crossSection.size()) + ": not drawn");
            return {};
        }
        // One value for all spine points, or one each (6.18.1); otherwise undefined: the last
        // value is used for the points it lacks.
        auto count = [&](const char* field, std::size_t have) {
            if (have > 1 && have != f.spine.size())
                warnAt(g, field,
                       std::string(field) + " of Extrusion has " + std::to_string(have) +
                           " values for " + std::to_string(f.spine.size()) +
                           " spine points: the last one used for the points it lacks");
        };
        count("scale", f.scale.size());
        count("orientation", f.orientation.size());
        if (f.scale.empty() || f.orientation.empty()) {
            warnAt(g, f.scale.empty() ? "scale" : "orientation",
                   "Extrusion scale and orientation need a value: default used");
            if (f.scale.empty()) f.scale = {{1, 1}};
            if (f.orientation.empty()) f.orientation = {{0, 0, 1, 0}};
        }
        Mesh mesh = extrusionMesh(f, textured);
        if (mesh.indices.empty())
            b.warn(g, "Extrusion point not finite (spine, crossSection or scale too large): "
                      "not drawn");
        return mesh;
    }

    void warnAt(const Node& g, const char* field, const std::string& message) {
        const Value* v = g.find(field);
        b.warn(v ? v->line : g.line, v ? v->column : g.column, message);
    }

    // 6.24 IndexedLineSet, 6.36 PointSet.
    SceneLines lines(const Node& g) {
        SceneLines l;
        l.points = g.type == "PointSet";
        std::vector<glm::vec3> points;
        if (const Node* coord = getNode(g, "coord")) points = getVec3List(b, *coord, "point");
        std::vector<glm::u8vec4> colors = colorList(getNode(g, "color"));
        if (l.points) {
            l.positions = points;
            if (colors.size() >= points.size() && !colors.empty())
                l.colors.assign(colors.begin(), colors.begin() + std::ptrdiff_t(points.size()));
            return l;
        }
        std::span<const double> coordIndex = getNumbers(g, "coordIndex");
        std::span<const double> colorIndex = getNumbers(g, "colorIndex");
        const bool perVertex = getBool(b, g, "colorPerVertex", true);
        std::size_t polyline = 0, bad = 0;
        long long previous = -1;
        glm::u8vec4 previousColor(255);
        for (std::size_t i = 0; i < coordIndex.size(); ++i) {
            double d = coordIndex[i];
            if (d == -1.0) {
                previous = -1;
                ++polyline;
                continue;
            }
            if (!(d >= 0 && d < double(points.size()))) {
                ++bad;
                previous = -1;
                continue;
            }
            glm::u8vec4 color(255);
            if (!colors.empty()) {
                double ci =
                    perVertex
                        ? (colorIndex.empty() ? d : (i < colorIndex.size() ? colorIndex[i] : -1))
                        : (colorIndex.empty()
                               ? double(polyline)
                               : (polyline < colorIndex.size() ? colorIndex[polyline] : -1));
                if (ci >= 0 && ci < double(colors.size())) color = colors[std::size_t(ci)];
            }
            if (previous >= 0) {
                auto base = static_cast<std::uint32_t>(l.positions.size());
                l.positions.push_back(points[std::size_t(previous)]);
                l.positions.push_back(points[std::size_t(d)]);
                l.colors.push_back(previousColor);
                l.colors.push_back(color);
                l.indices.insert(l.indices.end(), {base, base + 1});
            }
            previous = static_cast<long long>(d);
            previousColor = color;
        }
        if (colors.empty()) l.colors.clear();
        if (bad > 0)
            b.warn(g,
                   std::to_string(bad) + " coordIndex value(s) outside the coordinates: skipped");
        return l;
    }
};

} // namespace

void buildVrml2(Builder& b, const std::vector<NodePtr>& roots, const glm::mat4& matrix) {
    Reader2 reader{b, {}, {}, {}, false, {}, {}};
    reader.group(roots, matrix, -1);
}

} // namespace facet::vrml
