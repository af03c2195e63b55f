// Pixel rectangles (GL 1.5 sections 3.6-3.7, 4.3.3): the fragments of glDrawPixels, glCopyPixels
// and glBitmap. The rectangle's lower-left corner is an integer window position (Mesa rounds the
// raster position for DrawPixels/CopyPixels and floors it, with a small epsilon, for Bitmap);
// source column i, row j covers the window pixels whose centres satisfy
//   x + zx*i <= xw + 0.5 < x + zx*(i+1),   y + zy*j <= yw + 0.5 < y + zy*(j+1)
// (the intervals reversed for negative zoom). Fragments take z and every varying but the colour
// from the raster position and go through the whole per-fragment pipeline.
#pragma once

#include <cstdint>

#include "fragment/fragment_ops.hpp"
#include "raster/raster_common.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

struct PixelRectImage {
    int width = 0, height = 0;          // source size; row 0 is the bottom row
    const float* rgba = nullptr;        // width*height RGBA colours, or null: the constant colour
    const float* depth = nullptr;       // width*height window z, or null: the constant z
    const std::uint8_t* coverage = nullptr;  // width*height, 0 = no fragment (glBitmap), or null
};

struct PixelRectTarget {
    const FragmentState* fragment = nullptr;
    raster::PixelRect clip;             // scissor and framebuffer, top-down rows
    const VaryingSet* varyings = nullptr;
    const float* constant = nullptr;    // kMaxVaryings values: the raster position's varyings
    float z = 0.0f;                     // the raster position's window z
    int framebuffer_height = 0;
};

// Fragments of a pixel rectangle with lower-left corner (x, y) in GL window coordinates.
void draw_pixel_rectangle(const PixelRectTarget& t, int x, int y, float zoom_x, float zoom_y, const PixelRectImage& img);

// glDrawPixels / glCopyPixels of stencil indices: written straight into the stencil buffer (only
// the ownership, scissor and stencil write mask apply).
void draw_stencil_rectangle(DepthBuffer& db, const raster::PixelRect& clip, int framebuffer_height, int x, int y,
                            float zoom_x, float zoom_y, int width, int height, const std::uint8_t* values,
                            std::uint8_t write_mask);

}  // namespace fixpipe
