// frontends/viewer/framebuffer_image.h: a Framebuffer's colour as the image types of formats/.
//
// Contract
// - framebufferRows() is a view of fb's colour rows, top row first (the Framebuffer is bottom-up,
//   raster/framebuffer.h: the view walks it with a negative stride), for formats/io/png_writer.h:
//   no copy. Valid while fb is alive and not resized.
// - framebufferImage() copies the colour into an Image (top-down RGBA8), for the writers that
//   keep frames (the GIF of a turntable) and for tests.
// - One home for both: the CLI's render and sheet, the turntable and the window's screenshots all
//   write their PNG through these.
#pragma once

#include "formats/io/image_io.h"
#include "raster/framebuffer.h"

namespace facet {

ImageRows framebufferRows(const Framebuffer& fb);
Image framebufferImage(const Framebuffer& fb);

} // namespace facet
