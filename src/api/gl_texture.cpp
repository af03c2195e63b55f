// Texturing entry points (GL 1.5 sections 3.8, 2.11.4, 6.1.4; ARB_multitexture,
// ARB_texture_env_combine/crossbar): texture objects, images, parameters, environments, texgen and
// texture units. Each validates its arguments and records typed state (state/texture_state.hpp);
// prepare_texture_stage / prepare_texcoords build the per-batch state draw_dispatch hands down.
#include "api/gl_texture.hpp"
#include "api/list_pixels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <vector>

#include "api/api_support.hpp"
#include "api/gl_texture_pixels.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;
using fixpipe::api::saturating_cast;

namespace fixpipe::api {

bool* texture_capability(Context& ctx, GLenum cap) {
    TextureUnitState& u = ctx.texture.unit[ctx.active_texture];
    switch (cap) {
        case GL_TEXTURE_1D: return &u.enabled_1d;
        case GL_TEXTURE_2D: return &u.enabled_2d;
        case GL_TEXTURE_GEN_S: return &u.gen[0].enabled;
        case GL_TEXTURE_GEN_T: return &u.gen[1].enabled;
        case GL_TEXTURE_GEN_R: return &u.gen[2].enabled;
        case GL_TEXTURE_GEN_Q: return &u.gen[3].enabled;
        default: return nullptr;
    }
}

namespace {

// The texture a unit samples this batch: the enabled 2D texture if complete, else the enabled 1D
// texture if complete (Mesa's fixed-function target priority), else none.
const TextureObject* unit_texture(const Context& ctx, int u, int& first, int& last) {
    const TextureUnitState& us = ctx.texture.unit[u];
    if (us.enabled_2d) {
        const TextureObject& t = ctx.texture.bound(u, TextureTarget::Tex2D);
        if (texture_complete(t, first, last)) return &t;
    }
    if (us.enabled_1d) {
        const TextureObject& t = ctx.texture.bound(u, TextureTarget::Tex1D);
        if (texture_complete(t, first, last)) return &t;
    }
    return nullptr;
}

}  // namespace

const TextureStage* prepare_texture_stage(const Context& ctx) {
    static thread_local TextureStage stage;
    stage.count = 0;
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        int first = 0, last = 0;
        const TextureObject* t = unit_texture(ctx, u, first, last);
        if (!t) continue;
        TextureUnitStage& s = stage.units[stage.count++];
        s.unit = u;
        s.sampler = make_sampler(*t, first, last, ctx.texture.unit[u].env.lod_bias);
        s.env = derive_combine(ctx.texture.unit[u].env, t->levels[first].base);
    }
    return stage.count ? &stage : nullptr;
}

const TexCoordStage* prepare_texcoords(const Context& ctx) {
    static thread_local TexCoordStage stage;
    bool used[limits::kTextureUnits] = {};
    bool any = false;
    const Matrix* matrices[limits::kTextureUnits];
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        int first, last;
        used[u] = unit_texture(ctx, u, first, last) != nullptr;
        any = any || used[u];
        matrices[u] = &ctx.texture_matrix[u].top();
    }
    if (!any) return nullptr;
    prepare_texcoord_stage(ctx.texture.unit, used, matrices, ctx.modelview.top(), ctx.normalize, stage);
    return &stage;
}

void add_texture_varyings(const Context& ctx, VaryingSet& vs) {
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        int first, last;
        if (unit_texture(ctx, u, first, last)) vs.add(kVaryingTexcoord + 4 * u, 4);
    }
}

}  // namespace fixpipe::api

namespace {

using fixpipe::api::check_format_type;
using fixpipe::api::decode_internal_format;

bool decode_target(GLenum target, TextureTarget& t, bool& proxy) {
    switch (target) {
        case GL_TEXTURE_1D: t = TextureTarget::Tex1D; proxy = false; return true;
        case GL_TEXTURE_2D: t = TextureTarget::Tex2D; proxy = false; return true;
        case GL_PROXY_TEXTURE_1D: t = TextureTarget::Tex1D; proxy = true; return true;
        case GL_PROXY_TEXTURE_2D: t = TextureTarget::Tex2D; proxy = true; return true;
        default: return false;
    }
}

TextureObject& target_object(Context& ctx, TextureTarget t, bool proxy) {
    if (proxy) return t == TextureTarget::Tex1D ? ctx.texture.proxy_1d : ctx.texture.proxy_2d;
    return ctx.texture.bound(ctx.active_texture, t);
}

int max_level_count() { int n = 0; for (int s = limits::kMaxTextureSize; s > 0; s >>= 1) ++n; return n; }

// Texture image storage: crop the border, rebase, store; then regenerate mipmaps if asked.
void generate_mipmaps(TextureObject& tex);

void store_image(TextureObject& tex, int level, GLint internal_format, TexBaseFormat base, int w, int h, int border,
                 std::vector<std::uint8_t>& rgba) {
    TextureImage& im = tex.levels[level];
    const int iw = w - 2 * border, ih = tex.target == TextureTarget::Tex2D ? h - 2 * border : 1;
    im.width = iw;
    im.height = ih;
    im.internal_format = internal_format;
    im.base = base;
    if (border == 0) {
        im.texels = std::move(rgba);  // already iw x ih: no second copy (a 16384^2 image is 1 GiB)
    } else {
        im.texels.assign(static_cast<std::size_t>(iw) * ih * 4, 0);
        const int yb = tex.target == TextureTarget::Tex2D ? border : 0;
        for (int j = 0; j < ih; ++j)
            if (iw > 0)
                std::memcpy(&im.texels[static_cast<std::size_t>(j) * iw * 4],
                            &rgba[(static_cast<std::size_t>(j + yb) * w + border) * 4], static_cast<std::size_t>(iw) * 4);
    }
    fixpipe::api::rebase_rgba8(base, im.texels);
    if (tex.params.generate_mipmap && level == tex.params.base_level) generate_mipmaps(tex);
}

// GENERATE_MIPMAP: each level from the one above with a LINEAR, CLAMP_TO_EDGE lookup at the texel
// centres (Mesa's state tracker generates mipmaps with a linear-filtered blit).
void generate_mipmaps(TextureObject& tex) {
    const int base = tex.params.base_level;
    const bool is_2d = tex.target == TextureTarget::Tex2D;
    for (int l = base + 1; l < kMaxTextureLevels && l <= tex.params.max_level; ++l) {
        const TextureImage& src = tex.levels[l - 1];
        if (src.width <= 1 && src.height <= 1) break;
        TextureImage& dst = tex.levels[l];
        dst.width = std::max(1, src.width / 2);
        dst.height = is_2d ? std::max(1, src.height / 2) : 1;
        dst.internal_format = src.internal_format;
        dst.base = src.base;
        dst.texels.assign(static_cast<std::size_t>(dst.width) * dst.height * 4, 0);
        SamplerState s;
        s.is_2d = is_2d;
        s.wrap_s = s.wrap_t = TexWrap::ClampToEdge;
        s.min_filter = s.mag_filter = TexFilter::Linear;
        s.first = s.last = 0;
        s.level[0] = {src.texels.data(), src.width, src.height};
        const QuadLod lod;
        for (int j = 0; j < dst.height; ++j)
            for (int i = 0; i < dst.width; ++i) {
                const float sc = (static_cast<float>(i) + 0.5f) / static_cast<float>(dst.width);
                const float tc = (static_cast<float>(j) + 0.5f) / static_cast<float>(dst.height);
                float out[4];
                sample_texture(s, sc, tc, lod, out);
                for (int c = 0; c < 4; ++c) dst.texels[(static_cast<std::size_t>(j) * dst.width + i) * 4 + c] = float_to_ubyte(out[c]);
            }
    }
}

void tex_image(GLenum target_enum, int dims, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLint border,
               GLenum format, GLenum type, const void* pixels) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        const fixpipe::api::ListPixels copy = fixpipe::api::capture_pixels(*lc, format, type, w, h, pixels);  // unpacked now (section 5.4)
        FIXPIPE_COMPILE_INTO_LIST(fixpipe::api::with_unpack(copy, [=](const void* d) {
            tex_image(target_enum, dims, level, internal_format, w, h, border, format, type, d);
        }));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    // Binned primitives may sample this texture or be read by a copy (raster/scene.hpp).
    fixpipe::api::flush_rendering(*ctx);
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || (dims == 1) != (target == TextureTarget::Tex1D))
        return error(ctx, GL_INVALID_ENUM);
    if (const GLenum e = check_format_type(format, type); e != GL_NO_ERROR) return error(ctx, e);
    TexBaseFormat base;
    if (!decode_internal_format(internal_format, base)) return error(ctx, GL_INVALID_VALUE);
    if (dims == 1) h = 1;
    const int hb = dims == 2 ? border : 0;
    const int max_size = level >= 0 && level < max_level_count() ? limits::kMaxTextureSize >> level : 0;
    const bool size_ok = level >= 0 && level < kMaxTextureLevels && (border == 0 || border == 1) && w >= 2 * border &&
                         h >= 2 * hb && w - 2 * border <= max_size && h - 2 * hb <= max_size;
    if (proxy) {
        TextureObject& p = target_object(*ctx, target, true);
        if (level < 0 || level >= kMaxTextureLevels) return error(ctx, GL_INVALID_VALUE);
        TextureImage& im = p.levels[level];
        if (!size_ok) {
            im = TextureImage{};
            im.internal_format = 0;
            return;
        }
        im.width = w - 2 * border;
        im.height = h - 2 * hb;
        im.internal_format = internal_format;
        im.base = base;
        im.texels.clear();
        return;
    }
    if (!size_ok) return error(ctx, GL_INVALID_VALUE);
    std::vector<std::uint8_t> rgba;
    fixpipe::api::unpack_rgba8(ctx->unpack, format, type, w, h, pixels, rgba);
    store_image(target_object(*ctx, target, false), level, internal_format, base, w, h, border, rgba);
}

void tex_sub_image(GLenum target_enum, int dims, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                   GLenum type, const void* pixels) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        const fixpipe::api::ListPixels copy = fixpipe::api::capture_pixels(*lc, format, type, w, h, pixels);
        FIXPIPE_COMPILE_INTO_LIST(fixpipe::api::with_unpack(copy, [=](const void* d) {
            tex_sub_image(target_enum, dims, level, x, y, w, h, format, type, d);
        }));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    // Binned primitives may sample this texture or be read by a copy (raster/scene.hpp).
    fixpipe::api::flush_rendering(*ctx);
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || proxy || (dims == 1) != (target == TextureTarget::Tex1D))
        return error(ctx, GL_INVALID_ENUM);
    if (const GLenum e = check_format_type(format, type); e != GL_NO_ERROR) return error(ctx, e);
    if (level < 0 || level >= kMaxTextureLevels) return error(ctx, GL_INVALID_VALUE);
    TextureObject& tex = target_object(*ctx, target, false);
    TextureImage& im = tex.levels[level];
    if (!im.defined()) return error(ctx, GL_INVALID_OPERATION);
    if (dims == 1) { y = 0; h = 1; }
    if (w < 0 || h < 0 || x < 0 || y < 0 || static_cast<long long>(x) + w > im.width ||
        static_cast<long long>(y) + h > im.height)
        return error(ctx, GL_INVALID_VALUE);
    if (w == 0 || h == 0) return;
    std::vector<std::uint8_t> rgba;
    fixpipe::api::unpack_rgba8(ctx->unpack, format, type, w, h, pixels, rgba);
    fixpipe::api::rebase_rgba8(im.base, rgba);
    for (int j = 0; j < h; ++j)
        std::memcpy(&im.texels[(static_cast<std::size_t>(y + j) * im.width + x) * 4], &rgba[static_cast<std::size_t>(j) * w * 4],
                    static_cast<std::size_t>(w) * 4);
    if (tex.params.generate_mipmap && level == tex.params.base_level) generate_mipmaps(tex);
}

// The framebuffer's colour at GL window (x, y), RGBA8 (alpha 255 without an alpha channel; 0
// outside the buffer). 64-bit coordinates: a rectangle at x = INT_MAX must not wrap round into the
// window.
void read_framebuffer(const Context& ctx, long long x, long long y, std::uint8_t out[4]) {
    const ColorBuffer& cb = ctx.framebuffer.color;
    out[0] = out[1] = out[2] = 0;
    out[3] = 255;
    if (!cb.pixels || x < 0 || y < 0 || x >= cb.width || y >= cb.height) return;
    const std::uint8_t* p = cb.address(static_cast<int>(x), cb.height - 1 - static_cast<int>(y));
    for (int c = 0; c < 4; ++c)
        if (cb.offset[c] >= 0) out[c] = p[cb.offset[c]];
}

void read_framebuffer_rect(const Context& ctx, int x, int y, int w, int h, std::vector<std::uint8_t>& rgba) {
    rgba.assign(static_cast<std::size_t>(w) * h * 4, 0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            read_framebuffer(ctx, static_cast<long long>(x) + i, static_cast<long long>(y) + j,
                             &rgba[(static_cast<std::size_t>(j) * w + i) * 4]);
}

void copy_tex_image(GLenum target_enum, int dims, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei w,
                    GLsizei h, GLint border) {
    FIXPIPE_COMPILE_INTO_LIST(copy_tex_image(target_enum, dims, level, internal_format, x, y, w, h, border));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    // Binned primitives may sample this texture or be read by a copy (raster/scene.hpp).
    fixpipe::api::flush_rendering(*ctx);
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || proxy || (dims == 1) != (target == TextureTarget::Tex1D))
        return error(ctx, GL_INVALID_ENUM);
    TexBaseFormat base;
    if (!decode_internal_format(static_cast<GLint>(internal_format), base)) return error(ctx, GL_INVALID_VALUE);
    if (dims == 1) h = 1;
    const int hb = dims == 2 ? border : 0;
    const int max_size = level >= 0 && level < max_level_count() ? limits::kMaxTextureSize >> level : 0;
    if (level < 0 || level >= kMaxTextureLevels || (border != 0 && border != 1) || w < 2 * border || h < 2 * hb ||
        w - 2 * border > max_size || h - 2 * hb > max_size)
        return error(ctx, GL_INVALID_VALUE);
    std::vector<std::uint8_t> rgba;
    read_framebuffer_rect(*ctx, x, y, w, h, rgba);
    store_image(target_object(*ctx, target, false), level, static_cast<GLint>(internal_format), base, w, h, border, rgba);
}

void copy_tex_sub_image(GLenum target_enum, int dims, GLint level, GLint xoff, GLint yoff, GLint x, GLint y, GLsizei w,
                        GLsizei h) {
    FIXPIPE_COMPILE_INTO_LIST(copy_tex_sub_image(target_enum, dims, level, xoff, yoff, x, y, w, h));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    // Binned primitives may sample this texture or be read by a copy (raster/scene.hpp).
    fixpipe::api::flush_rendering(*ctx);
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || proxy || (dims == 1) != (target == TextureTarget::Tex1D))
        return error(ctx, GL_INVALID_ENUM);
    if (level < 0 || level >= kMaxTextureLevels) return error(ctx, GL_INVALID_VALUE);
    TextureObject& tex = target_object(*ctx, target, false);
    TextureImage& im = tex.levels[level];
    if (!im.defined()) return error(ctx, GL_INVALID_OPERATION);
    if (dims == 1) { yoff = 0; h = 1; }
    if (w < 0 || h < 0 || xoff < 0 || yoff < 0 || static_cast<long long>(xoff) + w > im.width ||
        static_cast<long long>(yoff) + h > im.height)
        return error(ctx, GL_INVALID_VALUE);
    if (w == 0 || h == 0) return;
    std::vector<std::uint8_t> rgba;
    read_framebuffer_rect(*ctx, x, y, w, h, rgba);
    fixpipe::api::rebase_rgba8(im.base, rgba);
    for (int j = 0; j < h; ++j)
        std::memcpy(&im.texels[(static_cast<std::size_t>(yoff + j) * im.width + xoff) * 4],
                    &rgba[static_cast<std::size_t>(j) * w * 4], static_cast<std::size_t>(w) * 4);
    if (tex.params.generate_mipmap && level == tex.params.base_level) generate_mipmaps(tex);
}

// ---- parameters --------------------------------------------------------------------------------

bool decode_wrap(GLenum v, TexWrap& w) {
    switch (v) {
        case GL_REPEAT: w = TexWrap::Repeat; return true;
        case GL_CLAMP: w = TexWrap::Clamp; return true;
        case GL_CLAMP_TO_EDGE: w = TexWrap::ClampToEdge; return true;
        case GL_CLAMP_TO_BORDER: w = TexWrap::ClampToBorder; return true;
        case GL_MIRRORED_REPEAT: w = TexWrap::MirroredRepeat; return true;
        default: return false;
    }
}
GLenum wrap_enum(TexWrap w) {
    switch (w) {
        case TexWrap::Repeat: return GL_REPEAT;
        case TexWrap::Clamp: return GL_CLAMP;
        case TexWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
        case TexWrap::ClampToBorder: return GL_CLAMP_TO_BORDER;
        case TexWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}
bool decode_filter(GLenum v, TexFilter& f) {
    switch (v) {
        case GL_NEAREST: f = TexFilter::Nearest; return true;
        case GL_LINEAR: f = TexFilter::Linear; return true;
        case GL_NEAREST_MIPMAP_NEAREST: f = TexFilter::NearestMipmapNearest; return true;
        case GL_LINEAR_MIPMAP_NEAREST: f = TexFilter::LinearMipmapNearest; return true;
        case GL_NEAREST_MIPMAP_LINEAR: f = TexFilter::NearestMipmapLinear; return true;
        case GL_LINEAR_MIPMAP_LINEAR: f = TexFilter::LinearMipmapLinear; return true;
        default: return false;
    }
}
GLenum filter_enum(TexFilter f) {
    static const GLenum e[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                               GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    return e[static_cast<int>(f)];
}

// values: the parameter as floats; is_int: it came from an integer call (colours are then
// normalized integers).
void tex_parameter(GLenum target_enum, GLenum pname, const double* values, int count, bool is_int) {
    std::array<double, 4> copy{};  // the values, copied for a display list
    for (int i = 0; i < count && i < 4; ++i) copy[i] = values[i];
    FIXPIPE_COMPILE_INTO_LIST(tex_parameter(target_enum, pname, copy.data(), count, is_int));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || proxy) return error(ctx, GL_INVALID_ENUM);
    TextureParams& p = target_object(*ctx, target, false).params;
    const double v = values[0];
    const GLenum e = static_cast<GLenum>(saturating_cast<long long>(v));
    switch (pname) {
        case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
            TexWrap w;
            if (!decode_wrap(e, w)) return error(ctx, GL_INVALID_ENUM);
            (pname == GL_TEXTURE_WRAP_S ? p.wrap_s : pname == GL_TEXTURE_WRAP_T ? p.wrap_t : p.wrap_r) = w;
            return;
        }
        case GL_TEXTURE_MIN_FILTER: {
            TexFilter f;
            if (!decode_filter(e, f)) return error(ctx, GL_INVALID_ENUM);
            p.min_filter = f;
            return;
        }
        case GL_TEXTURE_MAG_FILTER: {
            TexFilter f;
            if (!decode_filter(e, f) || is_mipmap_filter(f)) return error(ctx, GL_INVALID_ENUM);
            p.mag_filter = f;
            return;
        }
        case GL_TEXTURE_BORDER_COLOR:
            if (count < 4) return error(ctx, GL_INVALID_ENUM);
            // Clamped to [0, 1] when specified (GL 1.5 section 3.8.4); a NaN becomes 0, as in Mesa.
            for (int c = 0; c < 4; ++c) {
                const float f = is_int ? static_cast<float>((2.0 * values[c] + 1.0) / 4294967295.0) : static_cast<float>(values[c]);
                p.border_color[c] = std::isnan(f) ? 0.0f : std::clamp(f, 0.0f, 1.0f);
            }
            return;
        case GL_TEXTURE_MIN_LOD: p.min_lod = static_cast<float>(v); return;
        case GL_TEXTURE_MAX_LOD: p.max_lod = static_cast<float>(v); return;
        case GL_TEXTURE_LOD_BIAS: p.lod_bias = static_cast<float>(v); return;
        case GL_TEXTURE_BASE_LEVEL:
            if (v < 0) return error(ctx, GL_INVALID_VALUE);
            p.base_level = saturating_cast<int>(v);
            return;
        case GL_TEXTURE_MAX_LEVEL:
            if (v < 0) return error(ctx, GL_INVALID_VALUE);
            p.max_level = saturating_cast<int>(v);
            return;
        case GL_GENERATE_MIPMAP: p.generate_mipmap = v != 0; return;
        case GL_TEXTURE_PRIORITY: p.priority = std::clamp(static_cast<float>(v), 0.0f, 1.0f); return;
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

// Fills up to 4 values; returns the count, 0 for an unknown pname. colour: values are normalized.
int get_tex_parameter(Context& ctx, GLenum target_enum, GLenum pname, double out[4], bool& colour) {
    colour = false;
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy) || proxy) return -1;
    const TextureParams& p = target_object(ctx, target, false).params;
    switch (pname) {
        case GL_TEXTURE_WRAP_S: out[0] = wrap_enum(p.wrap_s); return 1;
        case GL_TEXTURE_WRAP_T: out[0] = wrap_enum(p.wrap_t); return 1;
        case GL_TEXTURE_WRAP_R: out[0] = wrap_enum(p.wrap_r); return 1;
        case GL_TEXTURE_MIN_FILTER: out[0] = filter_enum(p.min_filter); return 1;
        case GL_TEXTURE_MAG_FILTER: out[0] = filter_enum(p.mag_filter); return 1;
        case GL_TEXTURE_BORDER_COLOR: colour = true; for (int c = 0; c < 4; ++c) out[c] = p.border_color[c]; return 4;
        case GL_TEXTURE_MIN_LOD: out[0] = p.min_lod; return 1;
        case GL_TEXTURE_MAX_LOD: out[0] = p.max_lod; return 1;
        case GL_TEXTURE_LOD_BIAS: out[0] = p.lod_bias; return 1;
        case GL_TEXTURE_BASE_LEVEL: out[0] = p.base_level; return 1;
        case GL_TEXTURE_MAX_LEVEL: out[0] = p.max_level; return 1;
        case GL_GENERATE_MIPMAP: out[0] = p.generate_mipmap ? 1 : 0; return 1;
        case GL_TEXTURE_PRIORITY: out[0] = p.priority; return 1;
        case GL_TEXTURE_RESIDENT: out[0] = 1; return 1;
        default: return 0;
    }
}

GLint normalized_to_int(double f) {
    const double v = ((4294967295.0 * f) - 1.0) / 2.0;
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return -2147483647 - 1;
    return static_cast<GLint>(std::llround(v));
}

int get_tex_level_parameter(Context& ctx, GLenum target_enum, GLint level, GLenum pname, GLint& out) {
    TextureTarget target;
    bool proxy;
    if (!decode_target(target_enum, target, proxy)) return -1;
    if (level < 0 || level >= kMaxTextureLevels) return -2;
    const TextureImage& im = target_object(ctx, target, proxy).levels[level];
    const bool def = im.width > 0;
    const TexBaseFormat b = im.base;
    const bool has_rgb = def && (b == TexBaseFormat::RGB || b == TexBaseFormat::RGBA);
    const bool has_a = def && (b == TexBaseFormat::RGBA || b == TexBaseFormat::Alpha || b == TexBaseFormat::LuminanceAlpha);
    switch (pname) {
        case GL_TEXTURE_WIDTH: out = im.width; return 1;
        case GL_TEXTURE_HEIGHT: out = im.height; return 1;
        case GL_TEXTURE_DEPTH: out = def ? 1 : 0; return 1;
        case GL_TEXTURE_BORDER: out = 0; return 1;
        case GL_TEXTURE_INTERNAL_FORMAT: out = def ? im.internal_format : 1; return 1;
        case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: out = has_rgb ? 8 : 0; return 1;
        case GL_TEXTURE_ALPHA_SIZE: out = has_a ? 8 : 0; return 1;
        case GL_TEXTURE_LUMINANCE_SIZE:
            out = def && (b == TexBaseFormat::Luminance || b == TexBaseFormat::LuminanceAlpha) ? 8 : 0;
            return 1;
        case GL_TEXTURE_INTENSITY_SIZE: out = def && b == TexBaseFormat::Intensity ? 8 : 0; return 1;
        case GL_TEXTURE_COMPRESSED: out = 0; return 1;
        default: return 0;
    }
}

// ---- environment -------------------------------------------------------------------------------

bool decode_combine(GLenum v, bool alpha, CombineFunc& f) {
    switch (v) {
        case GL_REPLACE: f = CombineFunc::Replace; return true;
        case GL_MODULATE: f = CombineFunc::Modulate; return true;
        case GL_ADD: f = CombineFunc::Add; return true;
        case GL_ADD_SIGNED: f = CombineFunc::AddSigned; return true;
        case GL_INTERPOLATE: f = CombineFunc::Interpolate; return true;
        case GL_SUBTRACT: f = CombineFunc::Subtract; return true;
        case GL_DOT3_RGB: if (alpha) return false; f = CombineFunc::Dot3Rgb; return true;
        case GL_DOT3_RGBA: if (alpha) return false; f = CombineFunc::Dot3Rgba; return true;
        default: return false;
    }
}
GLenum combine_enum(CombineFunc f) {
    static const GLenum e[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    return e[static_cast<int>(f)];
}
bool decode_source(GLenum v, CombineSource& s) {
    switch (v) {
        case GL_TEXTURE: s = CombineSource::Texture; return true;
        case GL_CONSTANT: s = CombineSource::Constant; return true;
        case GL_PRIMARY_COLOR: s = CombineSource::PrimaryColor; return true;
        case GL_PREVIOUS: s = CombineSource::Previous; return true;
        default:
            if (v >= GL_TEXTURE0 && v < GL_TEXTURE0 + static_cast<GLenum>(limits::kTextureUnits)) {
                s = static_cast<CombineSource>(static_cast<int>(CombineSource::Texture0) + static_cast<int>(v - GL_TEXTURE0));
                return true;
            }
            return false;
    }
}
GLenum source_enum(CombineSource s) {
    switch (s) {
        case CombineSource::Texture: return GL_TEXTURE;
        case CombineSource::Constant: return GL_CONSTANT;
        case CombineSource::PrimaryColor: return GL_PRIMARY_COLOR;
        case CombineSource::Previous: return GL_PREVIOUS;
        default: return GL_TEXTURE0 + static_cast<GLenum>(static_cast<int>(s) - static_cast<int>(CombineSource::Texture0));
    }
}
bool decode_operand(GLenum v, bool alpha, CombineOperand& o) {
    switch (v) {
        case GL_SRC_COLOR: if (alpha) return false; o = CombineOperand::SrcColor; return true;
        case GL_ONE_MINUS_SRC_COLOR: if (alpha) return false; o = CombineOperand::OneMinusSrcColor; return true;
        case GL_SRC_ALPHA: o = CombineOperand::SrcAlpha; return true;
        case GL_ONE_MINUS_SRC_ALPHA: o = CombineOperand::OneMinusSrcAlpha; return true;
        default: return false;
    }
}
GLenum operand_enum(CombineOperand o) {
    static const GLenum e[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
    return e[static_cast<int>(o)];
}

void tex_env(GLenum target, GLenum pname, const double* values, int count, bool is_int) {
    std::array<double, 4> copy{};  // the values, copied for a display list
    for (int i = 0; i < count && i < 4; ++i) copy[i] = values[i];
    FIXPIPE_COMPILE_INTO_LIST(tex_env(target, pname, copy.data(), count, is_int));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    TexEnvState& env = ctx->texture.unit[ctx->active_texture].env;
    const double v = values[0];
    const GLenum e = static_cast<GLenum>(saturating_cast<long long>(v));
    if (target == GL_TEXTURE_FILTER_CONTROL) {
        if (pname != GL_TEXTURE_LOD_BIAS) return error(ctx, GL_INVALID_ENUM);
        env.lod_bias = static_cast<float>(v);
        return;
    }
    if (target != GL_TEXTURE_ENV) return error(ctx, GL_INVALID_ENUM);
    switch (pname) {
        case GL_TEXTURE_ENV_MODE:
            switch (e) {
                case GL_MODULATE: env.mode = TexEnvMode::Modulate; return;
                case GL_REPLACE: env.mode = TexEnvMode::Replace; return;
                case GL_DECAL: env.mode = TexEnvMode::Decal; return;
                case GL_BLEND: env.mode = TexEnvMode::Blend; return;
                case GL_ADD: env.mode = TexEnvMode::Add; return;
                case GL_COMBINE: env.mode = TexEnvMode::Combine; return;
                default: return error(ctx, GL_INVALID_ENUM);
            }
        case GL_TEXTURE_ENV_COLOR:
            if (count < 4) return error(ctx, GL_INVALID_ENUM);
            for (int c = 0; c < 4; ++c) {
                const double f = is_int ? (2.0 * values[c] + 1.0) / 4294967295.0 : values[c];
                env.color[c] = std::isnan(f) ? 0.0f : std::clamp(static_cast<float>(f), 0.0f, 1.0f);  // NaN: 0, as in Mesa
            }
            return;
        case GL_COMBINE_RGB: case GL_COMBINE_ALPHA: {
            CombineFunc f;
            if (!decode_combine(e, pname == GL_COMBINE_ALPHA, f)) return error(ctx, GL_INVALID_ENUM);
            (pname == GL_COMBINE_RGB ? env.combine_rgb : env.combine_alpha) = f;
            return;
        }
        case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB: case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA:
        case GL_SOURCE2_ALPHA: {
            CombineSource s;
            if (!decode_source(e, s)) return error(ctx, GL_INVALID_ENUM);
            if (pname >= GL_SOURCE0_ALPHA) env.source_alpha[pname - GL_SOURCE0_ALPHA] = s;
            else env.source_rgb[pname - GL_SOURCE0_RGB] = s;
            return;
        }
        case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA:
        case GL_OPERAND2_ALPHA: {
            const bool alpha = pname >= GL_OPERAND0_ALPHA;
            CombineOperand o;
            if (!decode_operand(e, alpha, o)) return error(ctx, GL_INVALID_ENUM);
            if (alpha) env.operand_alpha[pname - GL_OPERAND0_ALPHA] = o;
            else env.operand_rgb[pname - GL_OPERAND0_RGB] = o;
            return;
        }
        case GL_RGB_SCALE: case GL_ALPHA_SCALE:
            if (v != 1.0 && v != 2.0 && v != 4.0) return error(ctx, GL_INVALID_VALUE);
            (pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale) = static_cast<float>(v);
            return;
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

// Returns the value count (0: bad pname or target); colour: normalized values.
int get_tex_env(Context& ctx, GLenum target, GLenum pname, double out[4], bool& colour) {
    colour = false;
    const TexEnvState& env = ctx.texture.unit[ctx.active_texture].env;
    if (target == GL_TEXTURE_FILTER_CONTROL) {
        if (pname != GL_TEXTURE_LOD_BIAS) return 0;
        out[0] = env.lod_bias;
        return 1;
    }
    if (target != GL_TEXTURE_ENV) return 0;
    switch (pname) {
        case GL_TEXTURE_ENV_MODE: {
            static const GLenum m[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
            out[0] = m[static_cast<int>(env.mode)];
            return 1;
        }
        case GL_TEXTURE_ENV_COLOR: colour = true; for (int c = 0; c < 4; ++c) out[c] = env.color[c]; return 4;
        case GL_COMBINE_RGB: out[0] = combine_enum(env.combine_rgb); return 1;
        case GL_COMBINE_ALPHA: out[0] = combine_enum(env.combine_alpha); return 1;
        case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB: out[0] = source_enum(env.source_rgb[pname - GL_SOURCE0_RGB]); return 1;
        case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA: case GL_SOURCE2_ALPHA: out[0] = source_enum(env.source_alpha[pname - GL_SOURCE0_ALPHA]); return 1;
        case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: out[0] = operand_enum(env.operand_rgb[pname - GL_OPERAND0_RGB]); return 1;
        case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: out[0] = operand_enum(env.operand_alpha[pname - GL_OPERAND0_ALPHA]); return 1;
        case GL_RGB_SCALE: out[0] = env.rgb_scale; return 1;
        case GL_ALPHA_SCALE: out[0] = env.alpha_scale; return 1;
        default: return 0;
    }
}

// ---- texgen ------------------------------------------------------------------------------------

int decode_coord(GLenum coord) {
    switch (coord) {
        case GL_S: return 0;
        case GL_T: return 1;
        case GL_R: return 2;
        case GL_Q: return 3;
        default: return -1;
    }
}

void tex_gen(GLenum coord, GLenum pname, const double* values, int count) {
    std::array<double, 4> copy{};  // the values, copied for a display list
    for (int i = 0; i < count && i < 4; ++i) copy[i] = values[i];
    FIXPIPE_COMPILE_INTO_LIST(tex_gen(coord, pname, copy.data(), count));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    const int c = decode_coord(coord);
    if (c < 0) return error(ctx, GL_INVALID_ENUM);
    TexGenCoord& g = ctx->texture.unit[ctx->active_texture].gen[c];
    switch (pname) {
        case GL_TEXTURE_GEN_MODE: {
            const GLenum m = static_cast<GLenum>(saturating_cast<long long>(values[0]));
            switch (m) {
                case GL_OBJECT_LINEAR: g.mode = TexGenMode::ObjectLinear; return;
                case GL_EYE_LINEAR: g.mode = TexGenMode::EyeLinear; return;
                case GL_SPHERE_MAP: if (c >= 2) return error(ctx, GL_INVALID_ENUM); g.mode = TexGenMode::SphereMap; return;
                case GL_NORMAL_MAP: if (c == 3) return error(ctx, GL_INVALID_ENUM); g.mode = TexGenMode::NormalMap; return;
                case GL_REFLECTION_MAP: if (c == 3) return error(ctx, GL_INVALID_ENUM); g.mode = TexGenMode::ReflectionMap; return;
                default: return error(ctx, GL_INVALID_ENUM);
            }
        }
        case GL_OBJECT_PLANE:
            if (count < 4) return error(ctx, GL_INVALID_ENUM);
            for (int k = 0; k < 4; ++k) g.object_plane[k] = static_cast<float>(values[k]);
            return;
        case GL_EYE_PLANE: {
            if (count < 4) return error(ctx, GL_INVALID_ENUM);
            // (p1 p2 p3 p4) M^-1 with the modelview at the time of the call.
            Matrix inv;
            if (!invert(ctx->modelview.top(), inv)) inv = Matrix::identity();
            const float p[4] = {static_cast<float>(values[0]), static_cast<float>(values[1]), static_cast<float>(values[2]),
                                static_cast<float>(values[3])};
            for (int col = 0; col < 4; ++col)
                g.eye_plane[col] = ((p[0] * inv.at(0, col) + p[1] * inv.at(1, col)) + p[2] * inv.at(2, col)) + p[3] * inv.at(3, col);
            return;
        }
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

int get_tex_gen(Context& ctx, GLenum coord, GLenum pname, double out[4]) {
    const int c = decode_coord(coord);
    if (c < 0) return 0;
    const TexGenCoord& g = ctx.texture.unit[ctx.active_texture].gen[c];
    switch (pname) {
        case GL_TEXTURE_GEN_MODE: {
            static const GLenum m[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP};
            out[0] = m[static_cast<int>(g.mode)];
            return 1;
        }
        case GL_OBJECT_PLANE: for (int k = 0; k < 4; ++k) out[k] = g.object_plane[k]; return 4;
        case GL_EYE_PLANE: for (int k = 0; k < 4; ++k) out[k] = g.eye_plane[k]; return 4;
        default: return 0;
    }
}

template <class T>
void to_doubles(const T* in, int n, double* out) { for (int i = 0; i < n; ++i) out[i] = static_cast<double>(in[i]); }

// The vector forms of glTexParameter/glTexEnv: one value, or four for the colour parameter
// (integer colours are mapped from the integer range).
template <class T>
void set_vector(void (*apply)(GLenum, GLenum, const double*, int, bool), GLenum target, GLenum pname, const T* params,
                GLenum colour_pname) {
    if (!params) return;
    double v[4] = {};
    const bool colour = pname == colour_pname;
    to_doubles(params, colour ? 4 : 1, v);
    apply(target, pname, v, 4, colour && std::is_integral_v<T>);
}

// The matching queries: floats as stored; integers rounded, colours mapped to the integer range.
template <class T>
void get_vector(int (*query)(Context&, GLenum, GLenum, double*, bool&), GLenum target, GLenum pname, T* params) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    double v[4];
    bool colour = false;
    const int n = query(*ctx, target, pname, v, colour);
    if (n <= 0) return error(ctx, GL_INVALID_ENUM);
    if (!params) return;
    for (int i = 0; i < n; ++i) {
        if constexpr (std::is_integral_v<T>) params[i] = colour ? normalized_to_int(v[i]) : static_cast<GLint>(std::lround(v[i]));
        else params[i] = static_cast<T>(v[i]);
    }
}

}  // namespace

extern "C" {

// ---- objects -----------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (n < 0) return error(ctx, GL_INVALID_VALUE);
    if (!textures) return;
    // Consecutive names after the largest name in use, as Mesa hands them out.
    GLuint top = 0;
    for (const auto& kv : ctx->texture.objects) top = std::max(top, kv.first);
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = top + 1 + static_cast<GLuint>(i);
        auto obj = std::make_unique<TextureObject>();
        obj->name = name;
        ctx->texture.objects[name] = std::move(obj);
        textures[i] = name;
    }
}

GLAPI void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (n < 0) return error(ctx, GL_INVALID_VALUE);
    if (!textures) return;
    fixpipe::api::flush_rendering(*ctx);  // binned primitives may sample these textures
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = textures[i];
        if (name == 0 || !ctx->texture.find(name)) continue;
        for (TextureUnitState& u : ctx->texture.unit) {
            if (u.bound_1d == name) u.bound_1d = 0;
            if (u.bound_2d == name) u.bound_2d = 0;
        }
        ctx->texture.objects.erase(name);
    }
}

GLAPI void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
    FIXPIPE_COMPILE_INTO_LIST(glBindTexture(target, texture));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    TextureTarget t;
    bool proxy;
    if (!decode_target(target, t, proxy) || proxy) return error(ctx, GL_INVALID_ENUM);
    TextureUnitState& u = ctx->texture.unit[ctx->active_texture];
    if (texture != 0) {
        TextureObject* obj = ctx->texture.find(texture);
        if (obj && obj->has_target && obj->target != t) return error(ctx, GL_INVALID_OPERATION);
        if (!obj) {
            auto fresh = std::make_unique<TextureObject>();
            fresh->name = texture;
            obj = fresh.get();
            ctx->texture.objects[texture] = std::move(fresh);
        }
        if (!obj->has_target) {
            obj->target = t;
            obj->has_target = true;
        }
    }
    (t == TextureTarget::Tex1D ? u.bound_1d : u.bound_2d) = texture;
}

GLAPI GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
    Context* ctx = context_outside_begin_end();
    if (!ctx || texture == 0) return GL_FALSE;
    const TextureObject* obj = ctx->texture.find(texture);
    return obj && obj->has_target ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
    // Compiled into lists (GL 1.5 section 5.4 does not execute it immediately), the arrays copied now.
    if (Context* lc = context(); lc && lc->lists.building && lc->lists.replay_depth == 0 && n >= 0 && textures && priorities) {
        const std::vector<GLuint> names(textures, textures + n);
        const std::vector<GLclampf> values(priorities, priorities + n);
        FIXPIPE_COMPILE_INTO_LIST(glPrioritizeTextures(static_cast<GLsizei>(names.size()), names.data(), values.data()));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (n < 0) return fixpipe::api::compiled_error(ctx, GL_INVALID_VALUE);
    if (!textures || !priorities) return;
    for (GLsizei i = 0; i < n; ++i)
        if (TextureObject* obj = textures[i] ? ctx->texture.find(textures[i]) : nullptr)
            obj->params.priority = std::clamp(priorities[i], 0.0f, 1.0f);
}

GLAPI GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return GL_FALSE;
    if (n < 0) { error(ctx, GL_INVALID_VALUE); return GL_FALSE; }
    (void)residences;  // all textures are resident: GL_TRUE leaves residences untouched
    for (GLsizei i = 0; i < n; ++i)
        if (!textures || textures[i] == 0 || !ctx->texture.find(textures[i])) {
            error(ctx, GL_INVALID_VALUE);
            return GL_FALSE;
        }
    return GL_TRUE;
}

// ---- units ---------------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glActiveTexture(GLenum texture) {
    FIXPIPE_COMPILE_INTO_LIST(glActiveTexture(texture));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + static_cast<GLenum>(limits::kTextureUnits))
        return error(ctx, GL_INVALID_ENUM);
    ctx->active_texture = static_cast<int>(texture - GL_TEXTURE0);
}
GLAPI void GLAPIENTRY glActiveTextureARB(GLenum texture) { glActiveTexture(texture); }

GLAPI void GLAPIENTRY glClientActiveTexture(GLenum texture) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + static_cast<GLenum>(limits::kTextureUnits))
        return error(ctx, GL_INVALID_ENUM);
    ctx->texture.client_active = static_cast<int>(texture - GL_TEXTURE0);
}
GLAPI void GLAPIENTRY glClientActiveTextureARB(GLenum texture) { glClientActiveTexture(texture); }

// ---- images --------------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                                   GLenum format, GLenum type, const GLvoid* pixels) {
    tex_image(target, 1, level, internalformat, width, 1, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                   GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
    tex_image(target, 2, level, internalformat, width, height, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                      GLenum type, const GLvoid* pixels) {
    tex_sub_image(target, 1, level, xoffset, 0, width, 1, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
    tex_sub_image(target, 2, level, xoffset, yoffset, width, height, format, type, pixels);
}
GLAPI void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLint border) {
    copy_tex_image(target, 1, level, internalformat, x, y, width, 1, border);
}
GLAPI void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLsizei height, GLint border) {
    copy_tex_image(target, 2, level, internalformat, x, y, width, height, border);
}
GLAPI void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
    copy_tex_sub_image(target, 1, level, xoffset, 0, x, y, width, 1);
}
GLAPI void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                          GLsizei width, GLsizei height) {
    copy_tex_sub_image(target, 2, level, xoffset, yoffset, x, y, width, height);
}

GLAPI void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    TextureTarget t;
    bool proxy;
    if (!decode_target(target, t, proxy) || proxy) return error(ctx, GL_INVALID_ENUM);
    if (level < 0 || level >= kMaxTextureLevels) return error(ctx, GL_INVALID_VALUE);
    if (const GLenum e = check_format_type(format, type); e != GL_NO_ERROR) return error(ctx, e);
    const TextureImage& im = target_object(*ctx, t, false).levels[level];
    if (!im.defined() || !pixels) return;
    fixpipe::api::pack_rgba8(ctx->pack, im.base, format, type, im.width, im.height, im.texels.data(), pixels);
}

// ---- parameters ----------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    const double v[1] = {param};
    tex_parameter(target, pname, v, 1, false);
}
GLAPI void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
    const double v[1] = {static_cast<double>(param)};
    tex_parameter(target, pname, v, 1, false);
}
GLAPI void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
    set_vector(tex_parameter, target, pname, params, GL_TEXTURE_BORDER_COLOR);
}
GLAPI void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
    set_vector(tex_parameter, target, pname, params, GL_TEXTURE_BORDER_COLOR);
}

GLAPI void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
    get_vector(get_tex_parameter, target, pname, params);
}
GLAPI void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
    get_vector(get_tex_parameter, target, pname, params);
}

GLAPI void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    GLint v = 0;
    const int n = get_tex_level_parameter(*ctx, target, level, pname, v);
    if (n == -2) return error(ctx, GL_INVALID_VALUE);
    if (n <= 0) return error(ctx, GL_INVALID_ENUM);
    if (params) *params = v;
}
GLAPI void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
    GLint v = 0;
    glGetTexLevelParameteriv(target, level, pname, &v);
    Context* ctx = context();
    if (params && ctx) *params = static_cast<GLfloat>(v);
}

// ---- environment ---------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    const double v[1] = {param};
    tex_env(target, pname, v, 1, false);
}
GLAPI void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
    const double v[1] = {static_cast<double>(param)};
    tex_env(target, pname, v, 1, false);
}
GLAPI void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
    set_vector(tex_env, target, pname, params, GL_TEXTURE_ENV_COLOR);
}
GLAPI void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
    set_vector(tex_env, target, pname, params, GL_TEXTURE_ENV_COLOR);
}
GLAPI void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
    get_vector(get_tex_env, target, pname, params);
}
GLAPI void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
    get_vector(get_tex_env, target, pname, params);
}

// ---- texgen --------------------------------------------------------------------------------------

GLAPI void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
    const double v[1] = {static_cast<double>(param)};
    tex_gen(coord, pname, v, 1);
}
GLAPI void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
    const double v[1] = {param};
    tex_gen(coord, pname, v, 1);
}
GLAPI void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
    const double v[1] = {param};
    tex_gen(coord, pname, v, 1);
}
GLAPI void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
    if (!params) return;
    double v[4] = {};
    to_doubles(params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4, v);
    tex_gen(coord, pname, v, 4);
}
GLAPI void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
    if (!params) return;
    double v[4] = {};
    to_doubles(params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4, v);
    tex_gen(coord, pname, v, 4);
}
GLAPI void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
    if (!params) return;
    double v[4] = {};
    to_doubles(params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4, v);
    tex_gen(coord, pname, v, 4);
}

#define FIXPIPE_GET_TEXGEN(suffix, T)                                                        \
    GLAPI void GLAPIENTRY glGetTexGen##suffix##v(GLenum coord, GLenum pname, T* params) {    \
        Context* ctx = context_outside_begin_end();                                          \
        if (!ctx) return;                                                                    \
        double v[4];                                                                         \
        const int n = get_tex_gen(*ctx, coord, pname, v);                                    \
        if (n <= 0) return error(ctx, GL_INVALID_ENUM);                                      \
        if (params) for (int i = 0; i < n; ++i) params[i] = static_cast<T>(v[i]);            \
    }
FIXPIPE_GET_TEXGEN(i, GLint)
FIXPIPE_GET_TEXGEN(f, GLfloat)
FIXPIPE_GET_TEXGEN(d, GLdouble)
#undef FIXPIPE_GET_TEXGEN

}  // extern "C"
