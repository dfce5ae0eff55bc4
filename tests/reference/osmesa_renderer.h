// tests/reference/osmesa_renderer.h: the Mesa reference. Draws a ReferenceScene through OSMesa
// (Mesa's gallium llvmpipe, or softpipe) with the GL 1.x fixed pipeline, so that its picture
// can be compared with facet::Renderer's pixel by pixel.
//
// Contract
// - The PipelineState of each draw is translated call for call into GL 1.x state (see
//   applyState in the .cpp), line width, point size and polygon modes included; each draw is one
//   glDrawElements of its ReferencePrimitive. Light positions, spot directions and clip planes are
//   given to GL with the modelview set to the identity, because facet stores them in eye space
//   already.
// - A draw's clearBefore is a glClear just before it, with the scene's clear values under the
//   draw's glColorMask (4.2.3), as renderWithFacet() does it.
// - The result is a facet::Framebuffer: RGBA8 with R in the lowest byte, row 0 at the bottom
//   (OSMesa's default y-up layout), depth as float window z (24-bit in Mesa, read back with
//   glReadPixels), so it compares directly with the Framebuffer facet::Renderer fills.
// - Textures: each Texture a draw points at becomes a GL texture object with all of facet's
//   levels (glTexImage2D per level in the base internal format), for the duration of render(),
//   or until the next upload(); sampler, environment, texture matrix and fog are set per draw.
// - Mesa reads GALLIUM_DRIVER and LP_NUM_THREADS once per process, when the first OSMesa
//   context creates its screen: call configureMesa() before the first MesaContext, or set the
//   variables in the environment. Later changes have no effect.
// - A MesaContext owns one OSMesa context and makes it current on the calling thread for each
//   call; use it from one thread. Several contexts may exist; each call re-binds its own.
// - upload() copies a scene's arrays into GL buffer objects once; renderUploaded() then draws
//   it any number of times without re-sending geometry (what the benchmark measures).
#pragma once

#include "raster/framebuffer.h"
#include "tests/reference/test_scenes.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace facet::test {

// Sets GALLIUM_DRIVER (e.g. "llvmpipe", "softpipe"; empty leaves it alone) and, when
// threads > 0, LP_NUM_THREADS, overwriting the environment. Returns false (and changes
// nothing) if a MesaContext was already created in this process.
bool configureMesa(const std::string& driver, int threads);

class MesaContext {
public:
    // Creates an OSMesa RGBA context with a 24-bit depth buffer, an 8-bit stencil buffer and a
    // 16-bit-per-channel accumulation buffer (what facet's stencil and accumulation match). Throws std::runtime_error if OSMesa cannot create it.
    MesaContext();
    ~MesaContext();
    MesaContext(const MesaContext&) = delete;
    MesaContext& operator=(const MesaContext&) = delete;

    // glGetString(GL_RENDERER), e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName();

    // Clear + draws (from the scene's client arrays) + glFinish, then the picture into fb.
    void render(const ReferenceScene& scene, Framebuffer& fb);

    // Copies the scene's arrays into buffer objects and keeps its states; replaces any
    // earlier upload. The scene's arrays may be freed afterwards. Throws std::invalid_argument
    // for a draw with edge flags (not uploaded).
    void upload(const ReferenceScene& scene);
    // Clear + the uploaded draws + glFinish. The picture stays in the context until readBack.
    void renderUploaded();
    // The picture of the last render()/renderUploaded() call.
    void readBack(Framebuffer& fb);

    // Makes the context current on a width x height colour buffer, clears colour (to
    // clearColor) and depth over the whole buffer, runs `calls` -- the caller's own GL 1.x
    // calls, e.g. a library's GL back end linked against OSMesa -- then glFinish and the picture
    // into fb. Use a MesaContext of its own for this: `calls` may leave any GL state behind.
    void renderCalls(int width, int height, glm::vec4 clearColor,
                     const std::function<void()>& calls, Framebuffer& fb);

    // glTexImage2D(level 0 of `texture`) + glGenerateMipmap, then every level read back with
    // glGetTexImage (as RGBA texels, expanded like facet's): Mesa's mip chain of that image.
    std::vector<TextureLevel> generateMipmaps(const Texture& texture);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// The process-wide MesaContext, created on first use.
MesaContext& sharedMesaContext();

// render() with the process-wide MesaContext.
Framebuffer renderWithMesa(const ReferenceScene& scene);

} // namespace facet::test
