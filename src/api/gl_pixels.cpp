#include <memory>
#include <vector>
// Raster position and pixel rectangles (GL 1.5 sections 2.13, 3.6, 3.7, 4.3.3): glRasterPos*,
// glWindowPos*, glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer*, glPixelMap*.
// Validation and unpacking happen here; the fragments come from framebuffer/pixel_rect.cpp and go
// through the same per-fragment pipeline as primitives.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "api/api_support.hpp"
#include "api/list_pixels.hpp"
#include "api/fragment_dispatch.hpp"
#include "framebuffer/pixel_rect.hpp"
#include "fragment/tests.hpp"
#include "primitive/assembly.hpp"
#include "primitive/clip.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;
using fixpipe::api::saturating_cast;
using fixpipe::api::note_framebuffer_write;

namespace fixpipe::api {
PrimitiveState pixel_primitive_state(Context& ctx);                    // draw_dispatch.cpp
PipelineVertex raster_pos_vertex(Context& ctx, const SubmittedVertex& sv);  // draw_dispatch.cpp
}  // namespace fixpipe::api

namespace {

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// ---- raster position ----

void set_raster_pos(float x, float y, float z, float w) {
    FIXPIPE_COMPILE_INTO_LIST(set_raster_pos(x, y, z, w));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const CurrentAttributes& cur = ctx->current;
    SubmittedVertex sv{{x, y, z, w}, cur.color, cur.normal, cur.texcoord, cur.edge_flag};
    PipelineVertex pv = api::raster_pos_vertex(*ctx, sv);
    RasterPosState& rp = ctx->fragment_ops.raster_pos;
    PrimitiveOpsConfig ops;
    api::make_primitive_ops(*ctx, ops);
    if (pv.clip_mask || (ops.clip.count && user_clip_mask(pv, ops.clip))) {
        rp.valid = false;
        return;
    }
    const int fb_h = ctx->framebuffer.height();
    const ViewportTransform vp = ViewportTransform::make(ctx->viewport.x, ctx->viewport.y, ctx->viewport.width,
                                                         ctx->viewport.height, fb_h, ctx->depth.range_near,
                                                         ctx->depth.range_far);
    vp.project(pv);
    rp.valid = true;
    rp.window_gl[0] = pv.window[0];
    rp.window_gl[1] = static_cast<float>(fb_h) - pv.window[1];
    rp.window_gl[2] = pv.window[2];
    rp.window_gl[3] = pv.clip[3];
    for (int c = 0; c < 4; ++c) rp.color[c] = pv.varying[kVaryingColor + c];
    for (int u = 0; u < limits::kTextureUnits; ++u)
        for (int c = 0; c < 4; ++c) rp.texcoord[u][c] = pv.varying[kVaryingTexcoord + 4 * u + c];
    // The raster distance is the Euclidean eye-space distance (as Mesa reports it).
    rp.distance = ctx->fragment_ops.fog.source == FogSource::FogCoordinate
                      ? ctx->fragment_ops.current_fog_coord
                      : std::sqrt(pv.eye[0] * pv.eye[0] + pv.eye[1] * pv.eye[1] + pv.eye[2] * pv.eye[2]);
}

void set_window_pos(float x, float y, float z) {
    FIXPIPE_COMPILE_INTO_LIST(set_window_pos(x, y, z));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    RasterPosState& rp = ctx->fragment_ops.raster_pos;
    const double n = ctx->depth.range_near, f = ctx->depth.range_far;
    rp.valid = true;
    rp.window_gl[0] = x;
    rp.window_gl[1] = y;
    rp.window_gl[2] = static_cast<float>(n + static_cast<double>(clamp01(z)) * (f - n));
    rp.window_gl[3] = 1.0f;
    for (int c = 0; c < 4; ++c) rp.color[c] = clamp01(ctx->current.color[c]);
    rp.texcoord = ctx->current.texcoord;
    rp.distance = ctx->fragment_ops.fog.source == FogSource::FogCoordinate ? ctx->fragment_ops.current_fog_coord : 0.0f;
}

// ---- fragments ----

struct PixelDraw {
    PrimitiveState ps;
    float constant[kMaxVaryings] = {};
    PixelRectTarget target;
};

void prepare_draw(Context& ctx, PixelDraw& d) {
    d.ps = api::pixel_primitive_state(ctx);
    const RasterPosState& rp = ctx.fragment_ops.raster_pos;
    for (int c = 0; c < 4; ++c) d.constant[kVaryingColor + c] = rp.color[c];
    for (int u = 0; u < limits::kTextureUnits; ++u)
        for (int c = 0; c < 4; ++c) d.constant[kVaryingTexcoord + 4 * u + c] = rp.texcoord[u][c];
    d.constant[kVaryingFog] = rp.distance;
    d.target.fragment = &d.ps.fragment;
    d.target.clip = d.ps.clip_rect;
    d.target.varyings = &d.ps.varyings;
    d.target.constant = d.constant;
    d.target.z = rp.window_gl[2];
    d.target.framebuffer_height = ctx.framebuffer.height();
}

// ---- unpacking ----

enum class Kind { Color, Depth, Stencil, Index };

struct FormatInfo {
    Kind kind = Kind::Color;
    int components = 0;
    int channel[4] = {-1, -1, -1, -1};  // source component of R, G, B, A (-1: default); L -> RGB
    bool luminance = false;
};

bool decode_format(GLenum format, FormatInfo& f) {
    switch (format) {
        case GL_RED: f.components = 1; f.channel[0] = 0; return true;
        case GL_GREEN: f.components = 1; f.channel[1] = 0; return true;
        case GL_BLUE: f.components = 1; f.channel[2] = 0; return true;
        case GL_ALPHA: f.components = 1; f.channel[3] = 0; return true;
        case GL_RGB: f.components = 3; f.channel[0] = 0; f.channel[1] = 1; f.channel[2] = 2; return true;
        case GL_BGR: f.components = 3; f.channel[0] = 2; f.channel[1] = 1; f.channel[2] = 0; return true;
        case GL_RGBA: f.components = 4; f.channel[0] = 0; f.channel[1] = 1; f.channel[2] = 2; f.channel[3] = 3; return true;
        case GL_BGRA: f.components = 4; f.channel[0] = 2; f.channel[1] = 1; f.channel[2] = 0; f.channel[3] = 3; return true;
        case GL_LUMINANCE: f.components = 1; f.luminance = true; return true;
        case GL_LUMINANCE_ALPHA: f.components = 2; f.luminance = true; f.channel[3] = 1; return true;
        case GL_DEPTH_COMPONENT: f.kind = Kind::Depth; f.components = 1; return true;
        case GL_STENCIL_INDEX: f.kind = Kind::Stencil; f.components = 1; return true;
        case GL_COLOR_INDEX: f.kind = Kind::Index; f.components = 1; return true;
        default: return false;
    }
}

int type_size(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
        case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
        case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
        default: return 0;
    }
}

// One component: normalized value (colour, depth) or integer value (indices).
void read_component(const std::uint8_t* p, GLenum type, bool swap, double& normalized, long long& integer) {
    std::uint8_t b[4];
    const int n = type_size(type);
    for (int i = 0; i < n; ++i) b[i] = swap ? p[n - 1 - i] : p[i];
    switch (type) {
        // Unsigned bytes convert as Mesa's 8-bit path does: x * (float)(1/255), rounded in float.
        case GL_UNSIGNED_BYTE: integer = b[0]; normalized = static_cast<double>(b[0] * static_cast<float>(1.0 / 255.0)); return;
        case GL_BYTE: { const auto v = static_cast<std::int8_t>(b[0]); integer = v; normalized = (2.0 * v + 1.0) / 255.0; return; }
        case GL_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, b, 2); integer = v; normalized = v / 65535.0; return; }
        case GL_SHORT: { std::int16_t v; std::memcpy(&v, b, 2); integer = v; normalized = (2.0 * v + 1.0) / 65535.0; return; }
        case GL_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, b, 4); integer = v; normalized = v / 4294967295.0; return; }
        case GL_INT: { std::int32_t v; std::memcpy(&v, b, 4); integer = v; normalized = (2.0 * v + 1.0) / 4294967295.0; return; }
        case GL_FLOAT: { float v; std::memcpy(&v, b, 4); normalized = v; integer = saturating_cast<long long>(v); return; }
        default: normalized = 0; integer = 0;
    }
}

float map_lookup(const std::vector<float>& map, float c) {
    const int size = static_cast<int>(map.size());
    const int i = std::clamp(static_cast<int>(std::lround(clamp01(c) * static_cast<float>(size - 1))), 0, size - 1);
    return map[static_cast<std::size_t>(i)];
}

// Pixel transfer of one RGBA colour (GL 1.5 section 3.6.5): scale and bias, colour maps, clamp.
void transfer_color(const PixelTransferState& pt, float rgba[4]) {
    for (int c = 0; c < 4; ++c) rgba[c] = rgba[c] * pt.scale[c] + pt.bias[c];
    if (pt.map_color)
        for (int c = 0; c < 4; ++c) rgba[c] = map_lookup(pt.maps[6 + c], rgba[c]);
    for (int c = 0; c < 4; ++c) rgba[c] = clamp01(rgba[c]);
}

long long shift_index(const PixelTransferState& pt, long long v) {
    // Wrapping arithmetic (only the low bits of an index are used: maps and stencil mask them), and
    // shifts of 64 or more saturate: GL_INDEX_SHIFT and GL_INDEX_OFFSET may be any int, and a plain
    // shift or sum would be undefined behaviour (found by the gl_stream fuzzer,
    // tests/fuzz/regressions/gl_stream/index_shift_huge).
    const long long shift = pt.index_shift;
    unsigned long long u = static_cast<unsigned long long>(v);
    if (shift >= 64) u = 0;
    else if (shift >= 0) u <<= shift;
    else u = static_cast<unsigned long long>(v >> std::min(-shift, 63LL));
    return static_cast<long long>(u + static_cast<unsigned long long>(static_cast<long long>(pt.index_offset)));
}

float index_map(const std::vector<float>& map, long long index) {
    const long long size = static_cast<long long>(map.size());
    return map[static_cast<std::size_t>(index & (size - 1))];  // table sizes are powers of two
}

struct Unpacked {
    std::vector<float> rgba, depth;
    std::vector<std::uint8_t> stencil;
};

// Unpack a width x height image with the unpack state into colours (after pixel transfer),
// depths or stencil values.
void unpack_image(const Context& ctx, int w, int h, const FormatInfo& f, GLenum type, const void* pixels, Unpacked& out) {
    const PixelStoreState& u = ctx.unpack;
    const PixelTransferState& pt = ctx.fragment_ops.pixel;
    const int size = type_size(type);
    const int group = f.components * size;
    const int row_pixels = u.row_length > 0 ? u.row_length : w;
    std::size_t row_bytes = static_cast<std::size_t>(row_pixels) * group;
    if (size < u.alignment) row_bytes = (row_bytes + u.alignment - 1) / u.alignment * u.alignment;
    const auto* base = static_cast<const std::uint8_t*>(pixels) + static_cast<std::size_t>(u.skip_rows) * row_bytes +
                       static_cast<std::size_t>(u.skip_pixels) * group;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    if (f.kind == Kind::Color || f.kind == Kind::Index) out.rgba.assign(n * 4, 0.0f);
    if (f.kind == Kind::Depth) out.depth.assign(n, 0.0f);
    if (f.kind == Kind::Stencil) out.stencil.assign(n, 0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const std::uint8_t* p = base + j * row_bytes + static_cast<std::size_t>(i) * group;
            const std::size_t o = static_cast<std::size_t>(j) * w + i;
            double v[4] = {0, 0, 0, 0};
            long long iv[4] = {0, 0, 0, 0};
            for (int c = 0; c < f.components; ++c) read_component(p + c * size, type, u.swap_bytes, v[c], iv[c]);
            if (f.kind == Kind::Depth) {
                out.depth[o] = clamp01(static_cast<float>(v[0]) * pt.depth_scale + pt.depth_bias);
            } else if (f.kind == Kind::Stencil) {
                long long s = shift_index(pt, iv[0]);
                if (pt.map_stencil) s = static_cast<long long>(index_map(pt.maps[1], s));
                out.stencil[o] = static_cast<std::uint8_t>(s & 0xFF);
            } else if (f.kind == Kind::Index) {
                const long long idx = shift_index(pt, iv[0]);
                for (int c = 0; c < 4; ++c) out.rgba[o * 4 + c] = clamp01(index_map(pt.maps[2 + c], idx));
            } else {
                float rgba[4] = {0, 0, 0, 1};
                if (f.luminance) rgba[0] = rgba[1] = rgba[2] = static_cast<float>(v[0]);
                for (int c = 0; c < 4; ++c)
                    if (f.channel[c] >= 0) rgba[c] = static_cast<float>(v[f.channel[c]]);
                transfer_color(pt, rgba);
                std::copy_n(rgba, 4, &out.rgba[o * 4]);
            }
        }
}

void draw_unpacked(Context& ctx, int x, int y, int w, int h, const FormatInfo& f, const Unpacked& img) {
    const PixelTransferState& pt = ctx.fragment_ops.pixel;
    if (f.kind == Kind::Stencil) {
        const PrimitiveState ps = api::pixel_primitive_state(ctx);
        draw_stencil_rectangle(ctx.framebuffer.depth, ps.clip_rect, ctx.framebuffer.height(), x, y, pt.zoom_x, pt.zoom_y,
                               w, h, img.stencil.data(),
                               static_cast<std::uint8_t>(ctx.fragment_ops.stencil.front.write_mask & 0xFFu));
        return;
    }
    PixelDraw d;
    prepare_draw(ctx, d);
    PixelRectImage im;
    im.width = w;
    im.height = h;
    im.rgba = img.rgba.empty() ? nullptr : img.rgba.data();
    im.depth = img.depth.empty() ? nullptr : img.depth.data();
    draw_pixel_rectangle(d.target, x, y, pt.zoom_x, pt.zoom_y, im);
}

int pixel_map_index(GLenum map) {
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return -1;
    return static_cast<int>(map - GL_PIXEL_MAP_I_TO_I);
}

void pixel_map(GLenum map, GLsizei size, const float* values) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        // Only a valid size is copied (values holds `size` entries only then); an invalid one is
        // compiled as the error it gives, not read from values (found by the gl_stream fuzzer,
        // tests/fuzz/regressions/gl_stream/pixel_map_list_huge).
        if (size < 1 || size > kMaxPixelMapTable) {
            FIXPIPE_COMPILE_INTO_LIST(pixel_map(map, size, nullptr));
        } else if (values) {
            const auto copy = std::make_shared<std::vector<float>>(values, values + size);
            FIXPIPE_COMPILE_INTO_LIST(pixel_map(map, size, copy->data()));
        }
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const int m = pixel_map_index(map);
    if (m < 0) return error(ctx, GL_INVALID_ENUM);
    if (size < 1 || size > kMaxPixelMapTable) return error(ctx, GL_INVALID_VALUE);
    // Index maps (I_TO_*, S_TO_S) need a power-of-two size.
    if ((m <= 5) && (size & (size - 1))) return error(ctx, GL_INVALID_VALUE);
    if (!values) return;
    std::vector<float>& t = ctx->fragment_ops.pixel.maps[static_cast<std::size_t>(m)];
    t.assign(values, values + size);
    if (m >= 2)
        for (float& v : t) v = clamp01(v);  // colour maps hold [0, 1]
}

template <class T, class Convert>
void get_pixel_map(GLenum map, T* out, Convert convert) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const int m = pixel_map_index(map);
    if (m < 0) return error(ctx, GL_INVALID_ENUM);
    if (!out) return;
    const std::vector<float>& t = ctx->fragment_ops.pixel.maps[static_cast<std::size_t>(m)];
    for (std::size_t i = 0; i < t.size(); ++i) out[i] = convert(t[i], m <= 1);
}

void pixel_transfer(GLenum pname, float v) {
    FIXPIPE_COMPILE_INTO_LIST(pixel_transfer(pname, v));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    PixelTransferState& pt = ctx->fragment_ops.pixel;
    switch (pname) {
        case GL_RED_SCALE: pt.scale[0] = v; return;
        case GL_GREEN_SCALE: pt.scale[1] = v; return;
        case GL_BLUE_SCALE: pt.scale[2] = v; return;
        case GL_ALPHA_SCALE: pt.scale[3] = v; return;
        case GL_RED_BIAS: pt.bias[0] = v; return;
        case GL_GREEN_BIAS: pt.bias[1] = v; return;
        case GL_BLUE_BIAS: pt.bias[2] = v; return;
        case GL_ALPHA_BIAS: pt.bias[3] = v; return;
        case GL_DEPTH_SCALE: pt.depth_scale = v; return;
        case GL_DEPTH_BIAS: pt.depth_bias = v; return;
        case GL_MAP_COLOR: pt.map_color = v != 0.0f; return;
        case GL_MAP_STENCIL: pt.map_stencil = v != 0.0f; return;
        case GL_INDEX_SHIFT: pt.index_shift = saturating_cast<int>(v); return;
        case GL_INDEX_OFFSET: pt.index_offset = saturating_cast<int>(v); return;
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

}  // namespace

#define FIXPIPE_RASTERPOS(suffix, T)                                                                            \
    GLAPI void GLAPIENTRY glRasterPos2##suffix(T x, T y) { set_raster_pos(static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glRasterPos3##suffix(T x, T y, T z) {                                                \
        set_raster_pos(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f);             \
    }                                                                                                          \
    GLAPI void GLAPIENTRY glRasterPos4##suffix(T x, T y, T z, T w) {                                           \
        set_raster_pos(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w)); \
    }                                                                                                          \
    GLAPI void GLAPIENTRY glRasterPos2##suffix##v(const T* v) { if (v) glRasterPos2##suffix(v[0], v[1]); }      \
    GLAPI void GLAPIENTRY glRasterPos3##suffix##v(const T* v) { if (v) glRasterPos3##suffix(v[0], v[1], v[2]); } \
    GLAPI void GLAPIENTRY glRasterPos4##suffix##v(const T* v) { if (v) glRasterPos4##suffix(v[0], v[1], v[2], v[3]); }

#define FIXPIPE_WINDOWPOS(suffix, T)                                                                            \
    GLAPI void APIENTRY glWindowPos2##suffix(T x, T y) { set_window_pos(static_cast<float>(x), static_cast<float>(y), 0.0f); } \
    GLAPI void APIENTRY glWindowPos3##suffix(T x, T y, T z) {                                                  \
        set_window_pos(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));                   \
    }                                                                                                          \
    GLAPI void APIENTRY glWindowPos2##suffix##v(const T* v) { if (v) glWindowPos2##suffix(v[0], v[1]); }        \
    GLAPI void APIENTRY glWindowPos3##suffix##v(const T* v) { if (v) glWindowPos3##suffix(v[0], v[1], v[2]); }

extern "C" {

FIXPIPE_RASTERPOS(s, GLshort)
FIXPIPE_RASTERPOS(i, GLint)
FIXPIPE_RASTERPOS(f, GLfloat)
FIXPIPE_RASTERPOS(d, GLdouble)
FIXPIPE_WINDOWPOS(s, GLshort)
FIXPIPE_WINDOWPOS(i, GLint)
FIXPIPE_WINDOWPOS(f, GLfloat)
FIXPIPE_WINDOWPOS(d, GLdouble)

GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                               const GLubyte* bitmap) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        const fixpipe::api::ListPixels copy = fixpipe::api::capture_pixels(*lc, GL_COLOR_INDEX, GL_BITMAP, width, height, bitmap);
        FIXPIPE_COMPILE_INTO_LIST(fixpipe::api::with_unpack(copy, [=](const void* d) {
            glBitmap(width, height, xorig, yorig, xmove, ymove, static_cast<const GLubyte*>(d));
        }));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    RasterPosState& rp = ctx->fragment_ops.raster_pos;
    if (!rp.valid) return;
    fixpipe::api::flush_rendering(*ctx);
    // The lower-left corner, as Mesa places it: floor(raster position + 1e-4 - origin). A NaN,
    // infinite or far-away corner draws nothing (converting it to int would be undefined behaviour;
    // found by the gl_stream fuzzer, tests/fuzz/regressions/gl_stream/bitmap_nan_origin).
    const float corner_x = std::floor(rp.window_gl[0] + 0.0001f - xorig);
    const float corner_y = std::floor(rp.window_gl[1] + 0.0001f - yorig);
    if (bitmap && width > 0 && height > 0 && ctx->framebuffer.color.pixels && std::fabs(corner_x) < 1e9f &&
        std::fabs(corner_y) < 1e9f) {
        const int x = static_cast<int>(corner_x);
        const int y = static_cast<int>(corner_y);
        const PixelStoreState& u = ctx->unpack;
        const int row_pixels = u.row_length > 0 ? u.row_length : width;
        const std::size_t row_bytes =
            static_cast<std::size_t>(((row_pixels + 7) / 8 + u.alignment - 1) / u.alignment * u.alignment);
        std::vector<std::uint8_t> coverage(static_cast<std::size_t>(width) * height);
        for (int j = 0; j < height; ++j) {
            const GLubyte* row = bitmap + static_cast<std::size_t>(j + u.skip_rows) * row_bytes;
            for (int i = 0; i < width; ++i) {
                const int bit = i + u.skip_pixels;
                const int shift = u.lsb_first ? (bit % 8) : (7 - bit % 8);
                coverage[static_cast<std::size_t>(j) * width + i] = (row[bit / 8] >> shift) & 1;
            }
        }
        PixelDraw d;
        prepare_draw(*ctx, d);
        PixelRectImage im;
        im.width = width;
        im.height = height;
        im.coverage = coverage.data();
        draw_pixel_rectangle(d.target, x, y, 1.0f, 1.0f, im);
        note_framebuffer_write(*ctx, "glBitmap");
    }
    rp.window_gl[0] += xmove;
    rp.window_gl[1] += ymove;
}

GLAPI void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        const fixpipe::api::ListPixels copy = fixpipe::api::capture_pixels(*lc, format, type, width, height, pixels);
        FIXPIPE_COMPILE_INTO_LIST(fixpipe::api::with_unpack(copy, [=](const void* d) { glDrawPixels(width, height, format, type, d); }));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    FormatInfo f;
    if (!decode_format(format, f) || type_size(type) == 0) return error(ctx, GL_INVALID_ENUM);
    const DepthBuffer& db = ctx->framebuffer.depth;
    if ((f.kind == Kind::Depth && db.format == DepthFormat::None) || (f.kind == Kind::Stencil && db.stencil_bits() == 0))
        return error(ctx, GL_INVALID_OPERATION);
    const RasterPosState& rp = ctx->fragment_ops.raster_pos;
    if (!rp.valid || !pixels || width == 0 || height == 0 || !ctx->framebuffer.color.pixels) return;
    fixpipe::api::flush_rendering(*ctx);
    Unpacked img;
    unpack_image(*ctx, width, height, f, type, pixels, img);
    // Mesa rounds the raster position to the nearest pixel corner.
    draw_unpacked(*ctx, static_cast<int>(std::lround(rp.window_gl[0])), static_cast<int>(std::lround(rp.window_gl[1])),
                  width, height, f, img);
    note_framebuffer_write(*ctx, "glDrawPixels");
}

GLAPI void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
    FIXPIPE_COMPILE_INTO_LIST(glCopyPixels(x, y, width, height, type));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (width < 0 || height < 0) return error(ctx, GL_INVALID_VALUE);
    FormatInfo f;
    switch (type) {
        case GL_COLOR: f.kind = Kind::Color; break;
        case GL_DEPTH: f.kind = Kind::Depth; break;
        case GL_STENCIL: f.kind = Kind::Stencil; break;
        default: return error(ctx, GL_INVALID_ENUM);
    }
    Framebuffer& fb = ctx->framebuffer;
    if ((f.kind == Kind::Depth && fb.depth.format == DepthFormat::None) || (f.kind == Kind::Stencil && fb.depth.stencil_bits() == 0))
        return error(ctx, GL_INVALID_OPERATION);
    const RasterPosState& rp = ctx->fragment_ops.raster_pos;
    if (!rp.valid || width == 0 || height == 0 || !fb.color.pixels) return;
    fixpipe::api::flush_rendering(*ctx);
    // Read the whole source first (source and destination may overlap). Only the part of the source
    // inside the framebuffer is read and drawn, at its place in the destination (copies from outside
    // the window are undefined, GL 1.5 section 4.3.3; Mesa's st_CopyPixels clips the same way): a huge
    // or far-away rectangle neither allocates width x height pixels nor overflows x + i (found by the
    // gl_stream fuzzer, tests/fuzz/regressions/gl_stream/copy_pixels_huge).
    const int W = fb.width(), H = fb.height();
    const long long x0 = std::max<long long>(x, 0), y0 = std::max<long long>(y, 0);
    const long long x1 = std::min<long long>(static_cast<long long>(x) + width, W);
    const long long y1 = std::min<long long>(static_cast<long long>(y) + height, H);
    if (x0 >= x1 || y0 >= y1) return;
    const int cw = static_cast<int>(x1 - x0), ch = static_cast<int>(y1 - y0);
    const std::size_t n = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch);
    Unpacked img;
    const PixelTransferState& pt = ctx->fragment_ops.pixel;
    if (f.kind == Kind::Color) img.rgba.assign(n * 4, 0.0f);
    if (f.kind == Kind::Depth) img.depth.assign(n, 0.0f);
    if (f.kind == Kind::Stencil) img.stencil.assign(n, 0);
    for (int j = 0; j < ch; ++j)
        for (int i = 0; i < cw; ++i) {
            const int sx = static_cast<int>(x0) + i, sy = static_cast<int>(y0) + j;
            const int row = H - 1 - sy;
            const std::size_t o = static_cast<std::size_t>(j) * static_cast<std::size_t>(cw) + static_cast<std::size_t>(i);
            if (f.kind == Kind::Color) {
                const std::uint8_t* p = fb.color.address(sx, row);
                float rgba[4];
                for (int c = 0; c < 4; ++c) rgba[c] = fb.color.offset[c] >= 0 ? ubyte_to_float(p[fb.color.offset[c]]) : 1.0f;
                transfer_color(pt, rgba);
                std::copy_n(rgba, 4, &img.rgba[o * 4]);
            } else if (f.kind == Kind::Depth) {
                const float z = static_cast<float>(static_cast<double>(fb.depth.get(sx, row)) / fb.depth.max_value());
                img.depth[o] = clamp01(z * pt.depth_scale + pt.depth_bias);
            } else {
                long long s = shift_index(pt, stencil_get(fb.depth, sx, row));
                if (pt.map_stencil) s = static_cast<long long>(index_map(pt.maps[1], s));
                img.stencil[o] = static_cast<std::uint8_t>(s & 0xFF);
            }
        }
    const double dx = rp.window_gl[0] + static_cast<double>(x0 - x) * pt.zoom_x;
    const double dy = rp.window_gl[1] + static_cast<double>(y0 - y) * pt.zoom_y;
    if (!(std::fabs(dx) < 1e9 && std::fabs(dy) < 1e9)) return;  // far outside any window
    draw_unpacked(*ctx, static_cast<int>(std::lround(dx)), static_cast<int>(std::lround(dy)), cw, ch, f, img);
    note_framebuffer_write(*ctx, "glCopyPixels");
}

GLAPI void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
    FIXPIPE_COMPILE_INTO_LIST(glPixelZoom(xfactor, yfactor));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    ctx->fragment_ops.pixel.zoom_x = xfactor;
    ctx->fragment_ops.pixel.zoom_y = yfactor;
}

GLAPI void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) { pixel_transfer(pname, param); }
GLAPI void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) { pixel_transfer(pname, static_cast<float>(param)); }

GLAPI void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) { pixel_map(map, mapsize, values); }
GLAPI void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
    if (!values || mapsize < 1 || mapsize > kMaxPixelMapTable) return pixel_map(map, mapsize, nullptr);
    const bool index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    std::vector<float> v(static_cast<std::size_t>(mapsize));
    for (GLsizei i = 0; i < mapsize; ++i)
        v[static_cast<std::size_t>(i)] = index ? static_cast<float>(values[i]) : static_cast<float>(values[i] / 4294967295.0);
    pixel_map(map, mapsize, v.data());
}
GLAPI void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
    if (!values || mapsize < 1 || mapsize > kMaxPixelMapTable) return pixel_map(map, mapsize, nullptr);
    const bool index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    std::vector<float> v(static_cast<std::size_t>(mapsize));
    for (GLsizei i = 0; i < mapsize; ++i)
        v[static_cast<std::size_t>(i)] = index ? static_cast<float>(values[i]) : static_cast<float>(values[i] / 65535.0);
    pixel_map(map, mapsize, v.data());
}

GLAPI void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) {
    get_pixel_map(map, values, [](float v, bool) { return v; });
}
GLAPI void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) {
    get_pixel_map(map, values, [](float v, bool index) {
        return index ? static_cast<GLuint>(saturating_cast<long long>(v))  // low bits; a plain cast of a large or negative value is UB
                     : static_cast<GLuint>(std::llround(static_cast<double>(v) * 4294967295.0));
    });
}
GLAPI void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) {
    get_pixel_map(map, values, [](float v, bool index) {
        // Index maps hold any GLuint: their low 16 bits (found by the gl_stream fuzzer,
        // tests/fuzz/regressions/gl_stream/get_pixel_map_usv_large)
        return index ? static_cast<GLushort>(saturating_cast<long long>(v))
                     : static_cast<GLushort>(std::lround(static_cast<double>(v) * 65535.0));
    });
}

}  // extern "C"
