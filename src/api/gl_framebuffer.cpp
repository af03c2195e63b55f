// Whole-framebuffer entry points: glClear and glReadPixels.
#include <algorithm>
#include <cmath>

#include "api/api_support.hpp"
#include "framebuffer/clear.hpp"
#include "fragment/tests.hpp"
#include "framebuffer/read_pixels.hpp"

using namespace fixpipe;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;
using fixpipe::api::note_framebuffer_write;

namespace {

bool decode_pixel_format(GLenum format, PixelFormat& out) {
    switch (format) {
        case GL_RED: out = PixelFormat::Red; return true;
        case GL_GREEN: out = PixelFormat::Green; return true;
        case GL_BLUE: out = PixelFormat::Blue; return true;
        case GL_ALPHA: out = PixelFormat::Alpha; return true;
        case GL_RGB: out = PixelFormat::RGB; return true;
        case GL_RGBA: out = PixelFormat::RGBA; return true;
        case GL_BGR: out = PixelFormat::BGR; return true;
        case GL_BGRA: out = PixelFormat::BGRA; return true;
        case GL_LUMINANCE: out = PixelFormat::Luminance; return true;
        case GL_LUMINANCE_ALPHA: out = PixelFormat::LuminanceAlpha; return true;
        case GL_DEPTH_COMPONENT: out = PixelFormat::DepthComponent; return true;
        default: return false;
    }
}

bool decode_pixel_type(GLenum type, PixelType& out) {
    switch (type) {
        case GL_UNSIGNED_BYTE: out = PixelType::UnsignedByte; return true;
        case GL_BYTE: out = PixelType::Byte; return true;
        case GL_UNSIGNED_SHORT: out = PixelType::UnsignedShort; return true;
        case GL_SHORT: out = PixelType::Short; return true;
        case GL_UNSIGNED_INT: out = PixelType::UnsignedInt; return true;
        case GL_INT: out = PixelType::Int; return true;
        case GL_FLOAT: out = PixelType::Float; return true;
        default: return false;
    }
}

// The framebuffer region whole-buffer operations touch: all of it, or the scissor box (given in GL
// window coordinates, y up) when the scissor test is on.
ClearRegion clear_region(const Context& ctx) {
    const Framebuffer& fb = ctx.framebuffer;
    ClearRegion r{0, 0, fb.width(), fb.height()};
    if (ctx.scissor_enabled) {
        const ScissorBox& b = ctx.scissor;
        const long long h = fb.height();
        r.x0 = static_cast<int>(std::clamp<long long>(b.x, 0, fb.width()));
        r.x1 = static_cast<int>(std::clamp<long long>(static_cast<long long>(b.x) + b.width, 0, fb.width()));
        r.y0 = static_cast<int>(std::clamp<long long>(h - (static_cast<long long>(b.y) + b.height), 0, h));
        r.y1 = static_cast<int>(std::clamp<long long>(h - b.y, 0, h));
    }
    return r;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glClear(GLbitfield mask) {
    FIXPIPE_COMPILE_INTO_LIST(glClear(mask));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~known) return error(ctx, GL_INVALID_VALUE);
    Framebuffer& fb = ctx->framebuffer;
    const ClearRegion r = clear_region(*ctx);
    // Into the deferred frame, unless the accumulation buffer (cleared at once) or the tracer
    // (which records the clear as it happens) takes part.
    if (fb.color.pixels && !ctx->trace && !((mask & GL_ACCUM_BUFFER_BIT) && fb.accum.present)) {
        raster::SceneClear c;
        c.region = r;
        bool complete = true;
        if (mask & GL_COLOR_BUFFER_BIT) {
            c.color = &fb.color;
            c.color_value = ctx->color.clear_value;
            c.color_mask = ctx->color.write_mask;
            for (int k = 0; k < 4; ++k) complete = complete && (fb.color.offset[k] < 0 || c.color_mask[k]);
        } else {
            complete = false;
        }
        if ((mask & GL_DEPTH_BUFFER_BIT) && ctx->depth.write_mask && fb.depth.format != DepthFormat::None) {
            c.depth = &fb.depth;
            c.depth_value = ctx->depth.clear_value;
        } else if (fb.depth.format != DepthFormat::None) {
            complete = false;
        }
        if ((mask & GL_STENCIL_BUFFER_BIT) && fb.depth.stencil_bits() > 0) {
            c.stencil = &fb.depth;
            c.stencil_value = static_cast<std::uint8_t>(ctx->fragment_ops.stencil.clear_value & 0xFF);
            c.stencil_mask = static_cast<std::uint8_t>(ctx->fragment_ops.stencil.front.write_mask & 0xFFu);
            complete = complete && c.stencil_mask == 0xFF;
        } else if (fb.depth.stencil_bits() > 0) {
            complete = false;
        }
        c.complete = complete;
        fixpipe::api::defer_clear(*ctx, c);
        return;
    }
    fixpipe::api::flush_rendering(*ctx);
    if (mask & GL_COLOR_BUFFER_BIT) clear_color(fb.color, r, ctx->color.clear_value, ctx->color.write_mask);
    if ((mask & GL_DEPTH_BUFFER_BIT) && ctx->depth.write_mask) clear_depth(fb.depth, r, ctx->depth.clear_value);
    if ((mask & GL_ACCUM_BUFFER_BIT) && fb.accum.present)
        for (int row = r.y0; row < r.y1; ++row)
            for (int x = r.x0; x < r.x1; ++x) std::copy_n(ctx->color.accum_clear_value.data(), 4, fb.accum.at(x, row));
    if (mask & GL_STENCIL_BUFFER_BIT)  // issue 6: the front write mask applies (fragment/tests.hpp)
        clear_stencil(fb.depth, r.x0, r.y0, r.x1, r.y1, static_cast<std::uint8_t>(ctx->fragment_ops.stencil.clear_value & 0xFF),
                      static_cast<std::uint8_t>(ctx->fragment_ops.stencil.front.write_mask & 0xFFu));
    note_framebuffer_write(*ctx, "glClear");
}

GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   GLvoid* pixels) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    PixelFormat f;
    PixelType t;
    // GL_COLOR_INDEX is a valid format, but reading indices from RGBA colour buffers is
    // GL_INVALID_OPERATION (GL 1.5 section 4.3.2).
    if (format == GL_COLOR_INDEX) return error(ctx, decode_pixel_type(type, t) ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
    if (!decode_pixel_format(format, f) || !decode_pixel_type(type, t)) return error(ctx, GL_INVALID_ENUM);
    if (f == PixelFormat::DepthComponent && ctx->framebuffer.depth.format == DepthFormat::None)
        return error(ctx, GL_INVALID_OPERATION);
    if (!pixels || !ctx->framebuffer.color.pixels) return;
    fixpipe::api::flush_rendering(*ctx);
    const PackLayout pack{ctx->pack.alignment, ctx->pack.row_length, ctx->pack.skip_pixels, ctx->pack.skip_rows};
    read_pixels(ctx->framebuffer, x, y, width, height, f, t, pack, pixels);
}

GLAPI void GLAPIENTRY glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    FIXPIPE_COMPILE_INTO_LIST(glClearAccum(r, g, b, a));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    auto c = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, -1.0f, 1.0f); };
    ctx->color.accum_clear_value = {c(r), c(g), c(b), c(a)};
}

// GL 1.5 section 4.2.4: the operations work on the scissored region in float and keep the buffer
// within [-1, 1]; GL_RETURN writes value * accum to the colour buffer through the colour mask.
GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
    FIXPIPE_COMPILE_INTO_LIST(glAccum(op, value));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
        return error(ctx, GL_INVALID_ENUM);
    Framebuffer& fb = ctx->framebuffer;
    if (!fb.accum.present) return error(ctx, GL_INVALID_OPERATION);
    if (!fb.color.pixels) return;
    fixpipe::api::flush_rendering(*ctx);
    ClearRegion r = clear_region(*ctx);
    const ColorBuffer& cb = fb.color;
    auto clamp1 = [](float v) { return std::clamp(v, -1.0f, 1.0f); };
    for (int row = r.y0; row < r.y1; ++row)
        for (int x = r.x0; x < r.x1; ++x) {
            float* a = fb.accum.at(x, row);
            std::uint8_t* p = cb.address(x, row);
            float colour[4];
            for (int c = 0; c < 4; ++c) colour[c] = cb.offset[c] >= 0 ? ubyte_to_float(p[cb.offset[c]]) : 1.0f;
            for (int c = 0; c < 4; ++c) {
                switch (op) {
                    case GL_ACCUM: a[c] = clamp1(a[c] + value * colour[c]); break;
                    case GL_LOAD: a[c] = clamp1(value * colour[c]); break;
                    case GL_ADD: a[c] = clamp1(a[c] + value); break;
                    case GL_MULT: a[c] = clamp1(a[c] * value); break;
                    default:  // GL_RETURN
                        if (cb.offset[c] >= 0 && ctx->color.write_mask[c]) p[cb.offset[c]] = float_to_ubyte(value * a[c]);
                        break;
                }
            }
        }
    if (op == GL_RETURN) note_framebuffer_write(*ctx, "glAccum(GL_RETURN)");
}

}  // extern "C"
