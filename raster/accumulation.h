// raster/accumulation.h: the accumulation buffer (OpenGL 2.1, 4.2.4): glAccum's LOAD, ACCUM, ADD,
// MULT and RETURN, and glClearAccum.
//
// Contract
// - AccumulationBuffer is a float RGBA value per pixel, laid out as the Framebuffer's colour
//   (row 0 at the bottom). It belongs to its Framebuffer (Framebuffer::accumulation) and is
//   allocated on first use (ensureAccumulation()), so frames that never accumulate pay nothing;
//   a buffer of another size is reallocated, filled with 0 (GL leaves it undefined).
// - Colours read from the colour buffer are c = byte / 255 (2.14.9's inverse). With A the
//   accumulation value and v the operation's value (4.2.4):
//       LOAD   A = v * c          ACCUM  A = A + v * c
//       ADD    A = A + v          MULT   A = A * v
//       RETURN c = clamp(v * A, 0, 1), written round(c * 255) through the colour mask (4.2.2)
//   on all four channels. Values are not clamped between operations (GL: the buffer holds
//   [-1, 1] and leaves results outside it undefined; Mesa's 16-bit buffer wraps around there).
//   RETURN rounds to nearest, as every colour write does (quantizeUnorm8), so LOAD 1 then RETURN 1
//   gives back the same bytes; Mesa's 16-bit buffer (OSMesa: signed 16 bits per channel) agrees
//   within 1/255.
// - applyAccumulation() works on the rows [rowBegin, rowEnd): the Renderer
//   (Renderer::accumulate, raster/renderer.h) orders it with the draws and splits the rows
//   over its threads; each pixel depends only on itself, so the result does not depend on the
//   split. clearAccumulationRows() is glClear's ACCUM_BUFFER_BIT (4.2.3) on the same terms.
// - Not thread-safe beyond disjoint row ranges of one buffer.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

enum class AccumOp { Load, Accum, Add, Mult, Return };

struct AccumulationBuffer {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> values; // width * height, row 0 at the bottom; empty until first use
};

// Sizes `accum` to width x height (zeros) when it has another size; nothing otherwise.
void ensureAccumulation(AccumulationBuffer& accum, int width, int height);

// One glAccum(op, value) over the rows [rowBegin, rowEnd) of `color` (packed RGBA8, R in the
// lowest byte, raster/framebuffer.h) and `accum`, which must have the same size. colorBits is
// colorWriteBits() of the colour mask (raster/color_mask.h); only RETURN reads it.
void applyAccumulation(AccumulationBuffer& accum, std::uint32_t* color, AccumOp op, float value,
                       std::uint32_t colorBits, int rowBegin, int rowEnd);

// glClearAccum(value) + glClear(GL_ACCUM_BUFFER_BIT) over the rows [rowBegin, rowEnd); the value
// is clamped to [-1, 1] (glClearAccum, 4.2.3).
void clearAccumulationRows(AccumulationBuffer& accum, glm::vec4 value, int rowBegin, int rowEnd);

} // namespace facet
