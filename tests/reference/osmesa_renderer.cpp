#include "tests/reference/osmesa_renderer.h"

// libOSMesa exports every GL entry point it implements, buffer objects (GL 1.5) included, so
// the prototypes from glext.h link directly; no OSMesaGetProcAddress needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

namespace facet::test {

namespace {

std::atomic<bool> gContextCreated{false};

GLenum glCompare(CompareFunc func) {
    switch (func) {
    case CompareFunc::Never:
        return GL_NEVER;
    case CompareFunc::Less:
        return GL_LESS;
    case CompareFunc::Equal:
        return GL_EQUAL;
    case CompareFunc::LessEqual:
        return GL_LEQUAL;
    case CompareFunc::Greater:
        return GL_GREATER;
    case CompareFunc::NotEqual:
        return GL_NOTEQUAL;
    case CompareFunc::GreaterEqual:
        return GL_GEQUAL;
    case CompareFunc::Always:
        return GL_ALWAYS;
    }
    return GL_LESS;
}

GLenum glStencilOpOf(StencilOp op) {
    switch (op) {
    case StencilOp::Keep:
        return GL_KEEP;
    case StencilOp::Zero:
        return GL_ZERO;
    case StencilOp::Replace:
        return GL_REPLACE;
    case StencilOp::Incr:
        return GL_INCR;
    case StencilOp::Decr:
        return GL_DECR;
    case StencilOp::Invert:
        return GL_INVERT;
    case StencilOp::IncrWrap:
        return GL_INCR_WRAP;
    case StencilOp::DecrWrap:
        return GL_DECR_WRAP;
    }
    return GL_KEEP;
}

GLenum glBlendFactorOf(BlendFactor f) {
    switch (f) {
    case BlendFactor::Zero:
        return GL_ZERO;
    case BlendFactor::One:
        return GL_ONE;
    case BlendFactor::SrcColor:
        return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor:
        return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor:
        return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor:
        return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha:
        return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
        return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha:
        return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha:
        return GL_ONE_MINUS_DST_ALPHA;
    case BlendFactor::SrcAlphaSaturate:
        return GL_SRC_ALPHA_SATURATE;
    case BlendFactor::ConstantColor:
        return GL_CONSTANT_COLOR;
    case BlendFactor::OneMinusConstantColor:
        return GL_ONE_MINUS_CONSTANT_COLOR;
    case BlendFactor::ConstantAlpha:
        return GL_CONSTANT_ALPHA;
    case BlendFactor::OneMinusConstantAlpha:
        return GL_ONE_MINUS_CONSTANT_ALPHA;
    }
    return GL_ONE;
}

GLenum glBlendEquationOf(BlendEquation e) {
    switch (e) {
    case BlendEquation::Add:
        return GL_FUNC_ADD;
    case BlendEquation::Subtract:
        return GL_FUNC_SUBTRACT;
    case BlendEquation::ReverseSubtract:
        return GL_FUNC_REVERSE_SUBTRACT;
    case BlendEquation::Min:
        return GL_MIN;
    case BlendEquation::Max:
        return GL_MAX;
    }
    return GL_FUNC_ADD;
}

GLenum glPolygonModeOf(PolygonMode mode) {
    switch (mode) {
    case PolygonMode::Point:
        return GL_POINT;
    case PolygonMode::Line:
        return GL_LINE;
    case PolygonMode::Fill:
        return GL_FILL;
    }
    return GL_FILL;
}

GLenum glPrimitive(ReferencePrimitive primitive) {
    switch (primitive) {
    case ReferencePrimitive::Triangles:
        return GL_TRIANGLES;
    case ReferencePrimitive::Lines:
        return GL_LINES;
    case ReferencePrimitive::Points:
        return GL_POINTS;
    }
    return GL_TRIANGLES;
}

void enableIf(GLenum capability, bool on) {
    if (on)
        glEnable(capability);
    else
        glDisable(capability);
}

void setMaterial(GLenum face, const Material& material) {
    glMaterialfv(face, GL_AMBIENT, &material.ambient[0]);
    glMaterialfv(face, GL_DIFFUSE, &material.diffuse[0]);
    glMaterialfv(face, GL_SPECULAR, &material.specular[0]);
    glMaterialfv(face, GL_EMISSION, &material.emission[0]);
    glMaterialf(face, GL_SHININESS, material.shininess);
}

GLenum glWrap(TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Repeat:
        return GL_REPEAT;
    case TextureWrap::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case TextureWrap::Clamp:
        return GL_CLAMP;
    }
    return GL_REPEAT;
}

GLenum glFilter(TextureFilter filter) {
    switch (filter) {
    case TextureFilter::Nearest:
        return GL_NEAREST;
    case TextureFilter::Linear:
        return GL_LINEAR;
    case TextureFilter::NearestMipmapNearest:
        return GL_NEAREST_MIPMAP_NEAREST;
    case TextureFilter::LinearMipmapNearest:
        return GL_LINEAR_MIPMAP_NEAREST;
    case TextureFilter::NearestMipmapLinear:
        return GL_NEAREST_MIPMAP_LINEAR;
    case TextureFilter::LinearMipmapLinear:
        return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLenum glEnvMode(TextureEnvMode mode) {
    switch (mode) {
    case TextureEnvMode::Modulate:
        return GL_MODULATE;
    case TextureEnvMode::Replace:
        return GL_REPLACE;
    case TextureEnvMode::Decal:
        return GL_DECAL;
    case TextureEnvMode::Blend:
        return GL_BLEND;
    case TextureEnvMode::Add:
        return GL_ADD;
    }
    return GL_MODULATE;
}

GLenum glFogMode(FogMode mode) {
    switch (mode) {
    case FogMode::Linear:
        return GL_LINEAR;
    case FogMode::Exp:
        return GL_EXP;
    case FogMode::Exp2:
        return GL_EXP2;
    }
    return GL_EXP;
}

// A GL texture object holding every level of `texture` in its base internal format, so that
// Mesa samples exactly facet's texels (facet's mip chain included: the comparison tests
// sampling, not mipmap generation).
GLuint uploadTexture(const Texture& texture) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLenum format = GL_RGBA;
    switch (texture.format) {
    case TextureFormat::Luminance:
        format = GL_LUMINANCE;
        break;
    case TextureFormat::LuminanceAlpha:
        format = GL_LUMINANCE_ALPHA;
        break;
    case TextureFormat::Rgb:
        format = GL_RGB;
        break;
    case TextureFormat::Rgba:
        format = GL_RGBA;
        break;
    }
    const int n = componentCount(texture.format);
    std::vector<std::uint8_t> bytes;
    for (std::size_t l = 0; l < texture.levels.size(); ++l) {
        const TextureLevel& level = texture.levels[l];
        bytes.clear();
        for (const glm::u8vec4& t : level.texels) {
            const std::uint8_t all[4][4] = {
                {t.r}, {t.r, t.a}, {t.r, t.g, t.b}, {t.r, t.g, t.b, t.a}};
            bytes.insert(bytes.end(), all[n - 1], all[n - 1] + n);
        }
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), static_cast<GLint>(format), level.width,
                     level.height, 0, format, GL_UNSIGNED_BYTE, bytes.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL,
                    static_cast<GLint>(texture.levels.size()) - 1);
    return name;
}

// The texture unit and fog of a draw. `textureName` is the GL object of state.texture.texture.
void applyTextureAndFog(const PipelineState& state, GLuint textureName) {
    const TextureUnit& unit = state.texture;
    const bool texturing = unit.enabled && unit.texture != nullptr;
    enableIf(GL_TEXTURE_2D, texturing);
    glBindTexture(GL_TEXTURE_2D, texturing ? textureName : 0);
    if (texturing) {
        const TextureSampler& sampler = unit.sampler;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S,
                        static_cast<GLint>(glWrap(sampler.wrapS)));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T,
                        static_cast<GLint>(glWrap(sampler.wrapT)));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        static_cast<GLint>(glFilter(sampler.minFilter)));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                        static_cast<GLint>(glFilter(sampler.magFilter)));
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &sampler.borderColor[0]);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(glEnvMode(unit.envMode)));
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &unit.envColor[0]);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(&state.textureMatrix[0][0]);
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4fv(&state.currentTexCoord[0]);
    // Texture generation; eye planes are in eye space already (as the clip planes).
    glPushMatrix();
    glLoadIdentity();
    const GLenum coords[2] = {GL_S, GL_T};
    const GLenum genEnables[2] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T};
    for (int k = 0; k < 2; ++k) {
        const TexGen& gen = unit.texGen[static_cast<std::size_t>(k)];
        const GLint mode = gen.mode == TexGenMode::ObjectLinear ? GL_OBJECT_LINEAR
                           : gen.mode == TexGenMode::EyeLinear  ? GL_EYE_LINEAR
                                                                : GL_SPHERE_MAP;
        glTexGeni(coords[k], GL_TEXTURE_GEN_MODE, mode);
        glTexGenfv(coords[k], GL_OBJECT_PLANE, &gen.objectPlane[0]);
        glTexGenfv(coords[k], GL_EYE_PLANE, &gen.eyePlane[0]);
        enableIf(genEnables[k], gen.enabled);
    }
    glPopMatrix();

    const Fog& fog = state.fog;
    enableIf(GL_FOG, fog.enabled);
    glFogi(GL_FOG_MODE, static_cast<GLint>(glFogMode(fog.mode)));
    glFogfv(GL_FOG_COLOR, &fog.color[0]);
    glFogf(GL_FOG_DENSITY, fog.density);
    glFogf(GL_FOG_START, fog.start);
    glFogf(GL_FOG_END, fog.end);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
}

// Every piece of GL state a draw reads, from the PipelineState (nothing is left over from the
// previous draw).
void applyState(const PipelineState& state) {
    const Viewport& vp = state.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glDepthRange(vp.depthNear, vp.depthFar);

    // Lights and clip planes are in eye space already: give them to GL under an identity
    // modelview, so GL's own transformation (2.14.1, 2.12) leaves them unchanged.
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& light = state.lights[static_cast<std::size_t>(i)];
        const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
        glLightfv(id, GL_AMBIENT, &light.ambient[0]);
        glLightfv(id, GL_DIFFUSE, &light.diffuse[0]);
        glLightfv(id, GL_SPECULAR, &light.specular[0]);
        glLightfv(id, GL_POSITION, &light.position[0]);
        glLightfv(id, GL_SPOT_DIRECTION, &light.spotDirection[0]);
        glLightf(id, GL_SPOT_EXPONENT, light.spotExponent);
        glLightf(id, GL_SPOT_CUTOFF, light.spotCutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, light.constantAttenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, light.linearAttenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadraticAttenuation);
        enableIf(id, light.enabled);
    }
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        const ClipPlane& plane = state.clipPlanes[static_cast<std::size_t>(i)];
        const GLenum id = static_cast<GLenum>(GL_CLIP_PLANE0 + i);
        const GLdouble equation[4] = {plane.eyePlane.x, plane.eyePlane.y, plane.eyePlane.z,
                                      plane.eyePlane.w};
        glClipPlane(id, equation);
        enableIf(id, plane.enabled);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(&state.projection[0][0]);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(&state.modelview[0][0]);

    // Materials first with GL_COLOR_MATERIAL off, so that enabling it afterwards replaces
    // ambient and diffuse with the current colour, as PipelineState::colorMaterial says.
    glDisable(GL_COLOR_MATERIAL);
    setMaterial(GL_FRONT, state.frontMaterial);
    setMaterial(GL_BACK, state.backMaterial);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &state.lightModel.ambient[0]);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, state.lightModel.localViewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, state.lightModel.twoSide ? GL_TRUE : GL_FALSE);
    glColor4fv(&state.currentColor[0]);
    glNormal3fv(&state.currentNormal[0]);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    enableIf(GL_COLOR_MATERIAL, state.colorMaterial);
    enableIf(GL_LIGHTING, state.lighting);
    enableIf(GL_NORMALIZE, state.normalize);
    glShadeModel(state.shadeModel == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);

    enableIf(GL_CULL_FACE, state.cull != CullMode::None);
    switch (state.cull) {
    case CullMode::None:
        break;
    case CullMode::Back:
        glCullFace(GL_BACK);
        break;
    case CullMode::Front:
        glCullFace(GL_FRONT);
        break;
    case CullMode::FrontAndBack:
        glCullFace(GL_FRONT_AND_BACK);
        break;
    }
    glFrontFace(state.frontFace == FrontFace::CCW ? GL_CCW : GL_CW);

    glLineWidth(state.lineWidth);
    glPointSize(state.pointSize);
    glPolygonMode(GL_FRONT, glPolygonModeOf(state.polygonModeFront));
    glPolygonMode(GL_BACK, glPolygonModeOf(state.polygonModeBack));
    const PolygonOffset& offset = state.polygonOffset;
    glPolygonOffset(offset.factor, offset.units);
    enableIf(GL_POLYGON_OFFSET_FILL, offset.fill);
    enableIf(GL_POLYGON_OFFSET_LINE, offset.line);
    enableIf(GL_POLYGON_OFFSET_POINT, offset.point);

    enableIf(GL_DEPTH_TEST, state.depthTest);
    glDepthFunc(glCompare(state.depthFunc));
    glDepthMask(state.depthMask ? GL_TRUE : GL_FALSE);
    const ColorMask& m = state.colorMask;
    glColorMask(m.r ? GL_TRUE : GL_FALSE, m.g ? GL_TRUE : GL_FALSE, m.b ? GL_TRUE : GL_FALSE,
                m.a ? GL_TRUE : GL_FALSE);
    enableIf(GL_SCISSOR_TEST, state.scissor.enabled);
    glScissor(state.scissor.x, state.scissor.y, std::max(0, state.scissor.width),
              std::max(0, state.scissor.height));
    const StencilState& st = state.stencil;
    enableIf(GL_STENCIL_TEST, st.enabled);
    glStencilFunc(glCompare(st.func), st.ref, st.valueMask);
    glStencilOp(glStencilOpOf(st.fail), glStencilOpOf(st.depthFail), glStencilOpOf(st.depthPass));
    glStencilMask(st.writeMask);
    const Blend& blend = state.blend;
    enableIf(GL_BLEND, blend.enabled);
    glBlendFunc(glBlendFactorOf(blend.src), glBlendFactorOf(blend.dst));
    glBlendEquation(glBlendEquationOf(blend.equation));
    glBlendColor(blend.color.r, blend.color.g, blend.color.b, blend.color.a);
}

// glClear of `bits` (ClearBits) under the colour and depth masks applyState() set (4.2.3):
// depth is written whatever depthMask says, as facet's Renderer::clear() does.
void clearBetweenDraws(unsigned bits) {
    if (bits == 0) return;
    GLint depthMask = GL_TRUE;
    glGetIntegerv(GL_DEPTH_WRITEMASK, &depthMask);
    glDepthMask(GL_TRUE);
    glClear(((bits & kClearColor) ? GL_COLOR_BUFFER_BIT : 0u) |
            ((bits & kClearDepth) ? GL_DEPTH_BUFFER_BIT : 0u) |
            ((bits & kClearStencil) ? GL_STENCIL_BUFFER_BIT : 0u) |
            ((bits & kClearAccum) ? GL_ACCUM_BUFFER_BIT : 0u));
    glDepthMask(static_cast<GLboolean>(depthMask));
}

GLenum glAccumOp(AccumOp op) {
    switch (op) {
    case AccumOp::Load:
        return GL_LOAD;
    case AccumOp::Accum:
        return GL_ACCUM;
    case AccumOp::Add:
        return GL_ADD;
    case AccumOp::Mult:
        return GL_MULT;
    case AccumOp::Return:
        return GL_RETURN;
    }
    return GL_ACCUM;
}

// The draw's glAccum calls, under the colour mask applyState() set (RETURN honours it, 4.2.4).
void accumulateAfterDraw(const std::vector<ReferenceAccum>& steps) {
    for (const ReferenceAccum& a : steps) glAccum(glAccumOp(a.op), a.value);
}

struct UploadedDraw {
    std::vector<ReferenceAccum> accumAfter;
    PipelineState state;
    GLuint positions = 0, normals = 0, colors = 0, texCoords = 0, indices = 0;
    GLsizei indexCount = 0;
    GLenum mode = GL_TRIANGLES;
    unsigned clearBefore = 0;
};

} // namespace

bool configureMesa(const std::string& driver, int threads) {
    if (gContextCreated.load()) return false;
    if (!driver.empty()) setenv("GALLIUM_DRIVER", driver.c_str(), 1);
    if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    return true;
}

struct MesaContext::Impl {
    OSMesaContext context = nullptr;
    int width = 0, height = 0;
    std::vector<std::uint32_t> color; // OSMesa renders straight into this, row 0 at the bottom
    glm::vec4 clearColor{0, 0, 0, 1};
    float clearDepth = 1.0f;
    int clearStencil = 0;
    glm::vec4 clearAccum{0, 0, 0, 0};
    std::vector<UploadedDraw> uploaded;
    std::map<const Texture*, GLuint> textures; // of the current render() or upload()

    GLuint textureName(const Texture* texture) {
        if (!texture) return 0;
        auto [it, inserted] = textures.try_emplace(texture, 0u);
        if (inserted) it->second = uploadTexture(*texture);
        return it->second;
    }
    void freeTextures() {
        for (const auto& [texture, name] : textures) glDeleteTextures(1, &name);
        textures.clear();
    }

    // Binds the context to our colour buffer of w x h (reallocated when the size changes);
    // a no-op when it is bound already, so a frame loop pays nothing for it.
    void makeCurrent(int w, int h) {
        bool rebind = OSMesaGetCurrentContext() != context;
        if (w != width || h != height) {
            width = w;
            height = h;
            color.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0u);
            rebind = true;
        }
        if (rebind && !OSMesaMakeCurrent(context, color.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesaMakeCurrent failed");
    }

    void clear() {
        glViewport(0, 0, width, height);
        glDisable(GL_SCISSOR_TEST);                      // a scene's first clear is the whole
        glDepthMask(GL_TRUE);                            // glClear honours the depth mask (4.2.3)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE); // and the colour mask
        glClearColor(clearColor.r, clearColor.g, clearColor.b, clearColor.a);
        glClearDepth(clearDepth);
        glStencilMask(0xff); // and the stencil write mask
        glClearStencil(clearStencil);
        glClearAccum(clearAccum.r, clearAccum.g, clearAccum.b, clearAccum.a);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }

    void freeUploads() {
        for (UploadedDraw& draw : uploaded) {
            const GLuint buffers[5] = {draw.positions, draw.normals, draw.colors, draw.texCoords,
                                       draw.indices};
            glDeleteBuffers(5, buffers);
        }
        uploaded.clear();
        freeTextures();
    }
};

MesaContext::MesaContext() : impl_(std::make_unique<Impl>()) {
    gContextCreated.store(true);
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_ACCUM_BITS,
                              16,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              0};
    impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!impl_->context) impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    if (!impl_->context) throw std::runtime_error("OSMesaCreateContext failed");
    impl_->makeCurrent(16, 16);
    // GL defaults that PipelineState does not carry but that would change pixels; they are
    // context state, set once.
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

MesaContext::~MesaContext() {
    if (!impl_->context) return;
    impl_->makeCurrent(impl_->width, impl_->height);
    impl_->freeUploads();
    OSMesaDestroyContext(impl_->context);
}

std::string MesaContext::rendererName() {
    impl_->makeCurrent(impl_->width, impl_->height);
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? name : "";
}

void MesaContext::render(const ReferenceScene& scene, Framebuffer& fb) {
    impl_->makeCurrent(scene.width, scene.height);
    impl_->clearColor = scene.clearColor;
    impl_->clearDepth = scene.clearDepth;
    impl_->clearStencil = scene.clearStencil;
    impl_->clearAccum = scene.clearAccum;
    impl_->clear();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    // This call's textures live only until its end; an upload()'s stay for renderUploaded().
    std::map<const Texture*, GLuint> uploadedTextures = std::move(impl_->textures);
    impl_->textures.clear();
    for (const ReferenceDraw& draw : scene.draws) {
        applyState(draw.state);
        clearBetweenDraws(draw.clearBefore);
        applyTextureAndFog(draw.state, impl_->textureName(draw.state.texture.texture));
        if (!draw.vertices.texCoords.empty()) {
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, draw.vertices.texCoords.data());
        } else {
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, draw.vertices.positions.data());
        if (!draw.vertices.normals.empty()) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, 0, draw.vertices.normals.data());
        } else {
            glDisableClientState(GL_NORMAL_ARRAY);
        }
        if (!draw.vertices.colors.empty()) {
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, draw.vertices.colors.data());
        } else {
            glDisableClientState(GL_COLOR_ARRAY);
        }
        // GLboolean is an unsigned char: the flags are passed as they are.
        static_assert(sizeof(GLboolean) == sizeof(std::uint8_t));
        if (!draw.vertices.edgeFlags.empty()) {
            glEnableClientState(GL_EDGE_FLAG_ARRAY);
            glEdgeFlagPointer(0, draw.vertices.edgeFlags.data());
        } else {
            glDisableClientState(GL_EDGE_FLAG_ARRAY);
        }
        glDrawElements(glPrimitive(draw.primitive), static_cast<GLsizei>(draw.indices.size()),
                       GL_UNSIGNED_INT, draw.indices.data());
        accumulateAfterDraw(draw.accumAfter);
    }
    glFinish();
    impl_->freeTextures();
    impl_->textures = std::move(uploadedTextures);
    readBack(fb);
}

void MesaContext::upload(const ReferenceScene& scene) {
    impl_->makeCurrent(scene.width, scene.height);
    impl_->freeUploads();
    impl_->clearColor = scene.clearColor;
    impl_->clearDepth = scene.clearDepth;
    impl_->clearStencil = scene.clearStencil;
    impl_->clearAccum = scene.clearAccum;
    auto bufferOf = [](GLenum target, const void* data, std::size_t bytes) -> GLuint {
        if (bytes == 0) return 0;
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(target, buffer);
        glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
        glBindBuffer(target, 0);
        return buffer;
    };
    for (const ReferenceDraw& draw : scene.draws) {
        if (!draw.vertices.edgeFlags.empty())
            throw std::invalid_argument("MesaContext::upload: edge flags are not uploaded");
        UploadedDraw up;
        up.state = draw.state;
        up.positions = bufferOf(GL_ARRAY_BUFFER, draw.vertices.positions.data(),
                                draw.vertices.positions.size_bytes());
        up.normals = bufferOf(GL_ARRAY_BUFFER, draw.vertices.normals.data(),
                              draw.vertices.normals.size_bytes());
        up.colors = bufferOf(GL_ARRAY_BUFFER, draw.vertices.colors.data(),
                             draw.vertices.colors.size_bytes());
        up.texCoords = bufferOf(GL_ARRAY_BUFFER, draw.vertices.texCoords.data(),
                                draw.vertices.texCoords.size_bytes());
        impl_->textureName(draw.state.texture.texture);
        up.indices =
            bufferOf(GL_ELEMENT_ARRAY_BUFFER, draw.indices.data(), draw.indices.size_bytes());
        up.indexCount = static_cast<GLsizei>(draw.indices.size());
        up.mode = glPrimitive(draw.primitive);
        up.clearBefore = draw.clearBefore;
        up.accumAfter = draw.accumAfter;
        impl_->uploaded.push_back(up);
    }
}

void MesaContext::renderUploaded() {
    impl_->makeCurrent(impl_->width, impl_->height);
    impl_->clear();
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    for (const UploadedDraw& draw : impl_->uploaded) {
        applyState(draw.state);
        clearBetweenDraws(draw.clearBefore);
        applyTextureAndFog(draw.state, impl_->textureName(draw.state.texture.texture));
        if (draw.texCoords) {
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glBindBuffer(GL_ARRAY_BUFFER, draw.texCoords);
            glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
        } else {
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glBindBuffer(GL_ARRAY_BUFFER, draw.positions);
        glVertexPointer(3, GL_FLOAT, 0, nullptr);
        if (draw.normals) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glBindBuffer(GL_ARRAY_BUFFER, draw.normals);
            glNormalPointer(GL_FLOAT, 0, nullptr);
        } else {
            glDisableClientState(GL_NORMAL_ARRAY);
        }
        if (draw.colors) {
            glEnableClientState(GL_COLOR_ARRAY);
            glBindBuffer(GL_ARRAY_BUFFER, draw.colors);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, nullptr);
        } else {
            glDisableClientState(GL_COLOR_ARRAY);
        }
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, draw.indices);
        glDrawElements(draw.mode, draw.indexCount, GL_UNSIGNED_INT, nullptr);
        accumulateAfterDraw(draw.accumAfter);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glFinish();
}

void MesaContext::readBack(Framebuffer& fb) {
    Impl& impl = *impl_;
    impl.makeCurrent(impl.width, impl.height);
    glFinish();
    fb.width = impl.width;
    fb.height = impl.height;
    fb.color.assign(impl.color.begin(), impl.color.end());
    fb.depth.assign(impl.color.size(), 0.0f);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, impl.width, impl.height, GL_DEPTH_COMPONENT, GL_FLOAT, fb.depth.data());
}

void MesaContext::renderCalls(int width, int height, glm::vec4 clearColor,
                              const std::function<void()>& calls, Framebuffer& fb) {
    impl_->makeCurrent(width, height);
    impl_->clearColor = clearColor;
    impl_->clearDepth = 1.0f;
    impl_->clearStencil = 0;
    impl_->clear();
    calls();
    readBack(fb);
}

std::vector<TextureLevel> MesaContext::generateMipmaps(const Texture& texture) {
    impl_->makeCurrent(impl_->width, impl_->height);
    Texture base = texture;
    base.levels.resize(1);
    const GLuint name = uploadTexture(base);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000); // GL's default: the whole chain
    glGenerateMipmap(GL_TEXTURE_2D);
    std::vector<TextureLevel> levels;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int l = 0; l < fullMipCount(base.levels[0].width, base.levels[0].height); ++l) {
        TextureLevel& level = levels.emplace_back();
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &level.width);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &level.height);
        level.texels.resize(static_cast<std::size_t>(level.width) * level.height);
        glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, level.texels.data());
        // glGetTexImage returns luminance as (L, 0, 0, A) (4.3.2): expand as facet stores it.
        if (texture.format == TextureFormat::Luminance ||
            texture.format == TextureFormat::LuminanceAlpha)
            for (glm::u8vec4& t : level.texels) t.g = t.b = t.r;
    }
    glDeleteTextures(1, &name);
    return levels;
}

MesaContext& sharedMesaContext() {
    static MesaContext context;
    return context;
}

Framebuffer renderWithMesa(const ReferenceScene& scene) {
    Framebuffer fb;
    sharedMesaContext().render(scene, fb);
    return fb;
}

} // namespace facet::test
