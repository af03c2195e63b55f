// Client pixel data captured for a display list (GL 1.5 section 5.4: pixel data is unpacked when
// the command is compiled). The bytes the command would read are copied with the unpack state in
// force, and replay runs the command on the copy under that same state.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "state/context.hpp"

namespace fixpipe::api {

// Bytes per pixel of (format, type), or 0 when unknown; GL_BITMAP counts bits (returns -1).
inline int client_pixel_bytes(GLenum format, GLenum type) {
    int n = 0;
    switch (format) {
        case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_COLOR_INDEX:
        case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: n = 1; break;
        case GL_LUMINANCE_ALPHA: n = 2; break;
        case GL_RGB: case GL_BGR: n = 3; break;
        case GL_RGBA: case GL_BGRA: n = 4; break;
        default: return 0;
    }
    switch (type) {
        case GL_BITMAP: return -1;
        case GL_UNSIGNED_BYTE: case GL_BYTE: return n;
        case GL_UNSIGNED_SHORT: case GL_SHORT: return 2 * n;
        case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4 * n;
        case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
        case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
        case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
        case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
        case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
        default: return 0;
    }
}

struct ListPixels {
    std::shared_ptr<std::vector<std::uint8_t>> bytes;
    PixelStoreState unpack;
    const void* data() const { return bytes && !bytes->empty() ? bytes->data() : nullptr; }
};

// Copy the w x h image (rows as the unpack state lays them out) the command would read.
inline ListPixels capture_pixels(const Context& ctx, GLenum format, GLenum type, int w, int h, const void* data) {
    ListPixels p;
    p.unpack = ctx.unpack;
    p.bytes = std::make_shared<std::vector<std::uint8_t>>();
    if (!data || w <= 0 || h <= 0) return p;
    const int bpp = client_pixel_bytes(format, type);
    if (bpp == 0) return p;  // the command will report the bad enum when it runs
    const PixelStoreState& u = ctx.unpack;
    const std::size_t row_pixels = u.row_length > 0 ? u.row_length : w;
    std::size_t row_bytes, start;
    if (bpp < 0) {  // bitmaps: bits, rows padded to the alignment
        row_bytes = (row_pixels + 7) / 8;
        start = 0;
    } else {
        row_bytes = row_pixels * bpp;
        start = static_cast<std::size_t>(u.skip_pixels) * bpp;
    }
    const std::size_t a = u.alignment;
    row_bytes = (row_bytes + a - 1) / a * a;
    const std::size_t pixels_bytes = bpp < 0 ? (static_cast<std::size_t>(u.skip_pixels) + w + 7) / 8
                                             : static_cast<std::size_t>(w) * bpp;
    const std::size_t extent = static_cast<std::size_t>(u.skip_rows + h - 1) * row_bytes + start + pixels_bytes;
    p.bytes->resize(extent);
    std::memcpy(p.bytes->data(), data, extent);
    return p;
}

// Run `call` with the captured unpack state in force, then put the current state back.
template <class Call>
void with_unpack(const ListPixels& p, Call&& call) {
    Context* ctx = current_context();
    if (!ctx) return;
    const PixelStoreState saved = ctx->unpack;
    ctx->unpack = p.unpack;
    call(p.data());
    if (Context* now = current_context()) now->unpack = saved;
}

}  // namespace fixpipe::api
