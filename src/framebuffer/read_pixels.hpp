// glReadPixels' work: convert a rectangle of the framebuffer to the client's format and type and
// pack it with the GL_PACK_* pixel-store state (GL 1.5 section 4.3.2).
#pragma once

#include <cstddef>

#include "framebuffer/framebuffer.hpp"

namespace fixpipe {

enum class PixelFormat { Red, Green, Blue, Alpha, RGB, RGBA, BGR, BGRA, Luminance, LuminanceAlpha, DepthComponent };
enum class PixelType { UnsignedByte, Byte, UnsignedShort, Short, UnsignedInt, Int, Float };

struct PackLayout {
    int alignment = 4, row_length = 0, skip_pixels = 0, skip_rows = 0;
};

int components(PixelFormat f);
int type_size(PixelType t);
// Bytes from the start of a row to the start of the next (the spec's k times the size).
std::size_t packed_row_stride(const PackLayout& p, int width, PixelFormat f, PixelType t);

// x, y in GL window coordinates (origin bottom-left). Pixels outside the framebuffer are skipped.
void read_pixels(const Framebuffer& fb, int x, int y, int width, int height, PixelFormat f, PixelType t,
                 const PackLayout& pack, void* data);

}  // namespace fixpipe
