#include "fragment/texture_sample.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "pipeline/float_round.hpp"

namespace fixpipe {

namespace {

// Float to int32 as the SSE conversions do: NaN and out-of-range values give INT32_MIN.
std::int32_t to_int(float f) {
    if (!(f >= -2147483648.0f && f < 2147483648.0f)) return INT32_MIN;
    return static_cast<std::int32_t>(f);
}
std::int32_t ifloor(float f) { return to_int(floor_float(f)); }
std::int32_t iround(float f) { return to_int(std::nearbyint(f)); }  // round half to even
std::int32_t itrunc(float f) { return to_int(f); }
bool is_pot(int n) { return (n & (n - 1)) == 0; }
float ubyte_to_float_tex(std::uint8_t v) { return static_cast<float>(v) * static_cast<float>(1.0 / 255.0); }

// x - floor(x), and the same kept below 1 ("fract_safe").
float fract(float x) { return x - floor_float(x); }
float fract_safe(float x) { return std::min(fract(x), 0.99999994f); }

// Mirror function of the float path: |2 * (x/2 - round(x/2))|, NaN to 0.
float mirror(float x) {
    float c = x * 0.5f;
    const float f = c - std::nearbyint(c);
    c = f + f;
    c = std::fabs(c);
    return c > 0.0f ? c : 0.0f;
}

void ifloor_fract(float u, int& i, float& f) {
    const float fl = floor_float(u);
    i = to_int(fl);
    f = u - fl;
}

bool image_filter_linear(TexFilter f) {
    return f == TexFilter::Linear || f == TexFilter::LinearMipmapNearest || f == TexFilter::LinearMipmapLinear;
}
int mip_mode(TexFilter f) {  // 0 none, 1 nearest, 2 linear
    switch (f) {
        case TexFilter::NearestMipmapNearest: case TexFilter::LinearMipmapNearest: return 1;
        case TexFilter::NearestMipmapLinear: case TexFilter::LinearMipmapLinear: return 2;
        default: return 0;
    }
}

// --- fixed-point path ---------------------------------------------------------------------------

void fetch8(const SamplerLevel& l, int i, int j, std::uint8_t out[4]) {
    std::memcpy(out, l.texels + (static_cast<std::size_t>(j) * l.width + i) * 4, 4);
}

void sample_level_fixed(const SamplerState& s, const SamplerLevel& l, bool linear, float sc, float tc, std::uint8_t out[4]) {
    if (!linear) {
        const int i = texsample::nearest_fixed(sc, l.width, s.wrap_s);
        const int j = s.is_2d ? texsample::nearest_fixed(tc, l.height, s.wrap_t) : 0;
        fetch8(l, i, j, out);
        return;
    }
    int i0, i1, ws;
    texsample::linear_fixed(sc, l.width, s.wrap_s, i0, i1, ws);
    std::uint8_t a[4], b[4];
    if (!s.is_2d) {
        fetch8(l, i0, 0, a);
        fetch8(l, i1, 0, b);
        for (int c = 0; c < 4; ++c) out[c] = texsample::lerp8(a[c], b[c], ws);
        return;
    }
    int j0, j1, wt;
    texsample::linear_fixed(tc, l.height, s.wrap_t, j0, j1, wt);
    std::uint8_t c0[4], c1[4];
    fetch8(l, i0, j0, a);
    fetch8(l, i1, j0, b);
    fetch8(l, i0, j1, c0);
    fetch8(l, i1, j1, c1);
    for (int c = 0; c < 4; ++c) {
        const std::uint8_t r0 = texsample::lerp8(a[c], b[c], ws);
        const std::uint8_t r1 = texsample::lerp8(c0[c], c1[c], ws);
        out[c] = texsample::lerp8(r0, r1, wt);
    }
}

// --- float path ---------------------------------------------------------------------------------

void fetchf(const SamplerState& s, const SamplerLevel& l, int i, int j, float out[4]) {
    const bool outside = i < 0 || i >= l.width || (s.is_2d && (j < 0 || j >= l.height));
    if (outside) {
        for (int c = 0; c < 4; ++c) out[c] = s.border[c];
        return;
    }
    const std::uint8_t* p = l.texels + (static_cast<std::size_t>(j) * l.width + i) * 4;
    for (int c = 0; c < 4; ++c) out[c] = ubyte_to_float_tex(p[c]);
}

float lerpf(float v0, float v1, float w) { return v0 + w * (v1 - v0); }

void sample_level_float(const SamplerState& s, const SamplerLevel& l, bool linear, float sc, float tc, float out[4]) {
    if (!linear) {
        const int i = texsample::nearest_float(sc, l.width, s.wrap_s);
        const int j = s.is_2d ? texsample::nearest_float(tc, l.height, s.wrap_t) : 0;
        fetchf(s, l, i, j, out);
        return;
    }
    int i0, i1;
    float ws;
    texsample::linear_float(sc, l.width, s.wrap_s, i0, i1, ws);
    float a[4], b[4];
    if (!s.is_2d) {
        fetchf(s, l, i0, 0, a);
        fetchf(s, l, i1, 0, b);
        for (int c = 0; c < 4; ++c) out[c] = lerpf(a[c], b[c], ws);
        return;
    }
    int j0, j1;
    float wt;
    texsample::linear_float(tc, l.height, s.wrap_t, j0, j1, wt);
    float c0[4], c1[4];
    fetchf(s, l, i0, j0, a);
    fetchf(s, l, i1, j0, b);
    fetchf(s, l, i0, j1, c0);
    fetchf(s, l, i1, j1, c1);
    for (int c = 0; c < 4; ++c) out[c] = lerpf(lerpf(a[c], b[c], ws), lerpf(c0[c], c1[c], ws), wt);
}

}  // namespace

namespace texsample {

int float_exponent(float x) { return static_cast<int>((std::bit_cast<std::uint32_t>(x) >> 23) & 0xFF) - 127; }

float fast_log2(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const float mant = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u);
    return static_cast<float>(float_exponent(x) - 1) + mant;
}

std::uint8_t lerp8(std::uint8_t v0, std::uint8_t v1, int w) {
    const int d = static_cast<int>(v1) - static_cast<int>(v0);
    return static_cast<std::uint8_t>((v0 + ((w * d + 128) >> 8)) & 0xFF);
}

int nearest_fixed(float s, int size, TexWrap wrap) {
    if (wrap == TexWrap::Repeat) {
        if (is_pot(size)) return ifloor(s * static_cast<float>(size)) & (size - 1);
        return std::clamp(itrunc(fract_safe(s) * static_cast<float>(size)), 0, size - 1);
    }
    return std::clamp(ifloor(s * static_cast<float>(size)), 0, size - 1);  // CLAMP_TO_EDGE
}

void linear_fixed(float s, int size, TexWrap wrap, int& i0, int& i1, int& weight) {
    const int last = size - 1;
    if (wrap == TexWrap::Repeat && !is_pot(size)) {
        float f = fract(s);
        f = f * static_cast<float>(size);
        f = f * 256.0f;
        const std::int32_t c = static_cast<std::int32_t>(static_cast<std::uint32_t>(iround(f)) - 128u);
        weight = c & 255;
        i0 = c >> 8;
        if (i0 < 0) i0 = last;
        i0 = std::min(i0, last);
        i1 = i0 != last ? i0 + 1 : 0;
        return;
    }
    const float scale = static_cast<float>(size) * 256.0f;
    const std::int32_t c = static_cast<std::int32_t>(static_cast<std::uint32_t>(iround(s * scale)) - 128u);
    weight = c & 255;
    i0 = c >> 8;
    i1 = static_cast<std::int32_t>(static_cast<std::uint32_t>(i0) + 1u);
    if (wrap == TexWrap::Repeat) {
        i0 &= last;
        i1 &= last;
    } else {
        i0 = std::clamp(i0, 0, last);
        i1 = std::clamp(i1, 0, last);
    }
}

int nearest_float(float s, int size, TexWrap wrap) {
    const float len = static_cast<float>(size);
    switch (wrap) {
        case TexWrap::Repeat:
            if (is_pot(size)) return ifloor(s * len) & (size - 1);
            return std::clamp(itrunc(fract_safe(s) * len), 0, size - 1);
        case TexWrap::Clamp:
        case TexWrap::ClampToEdge: return std::clamp(itrunc(s * len), 0, size - 1);
        case TexWrap::ClampToBorder: return ifloor(s * len);  // outside: border colour
        case TexWrap::MirroredRepeat: return std::min(itrunc(mirror(s) * len), size - 1);
    }
    return 0;
}

void linear_float(float s, int size, TexWrap wrap, int& i0, int& i1, float& weight) {
    const float len = static_cast<float>(size);
    const int last = size - 1;
    float u;
    switch (wrap) {
        case TexWrap::Repeat:
            if (is_pot(size)) {
                u = s * len - 0.5f;
                ifloor_fract(u, i0, weight);
                i1 = i0 + 1;
                i0 &= last;
                i1 &= last;
            } else {
                u = fract(s) * len;
                u = u - 0.5f;
                ifloor_fract(u, i0, weight);
                if (i0 < 0) i0 = last;
                i1 = i0 != last ? i0 + 1 : 0;
            }
            return;
        case TexWrap::Clamp:
            u = std::clamp(s * len, 0.0f, len);
            u = u - 0.5f;
            ifloor_fract(u, i0, weight);
            i1 = i0 + 1;  // -1 and size are border texels
            return;
        case TexWrap::ClampToEdge:
            u = s * len;
            u = u < len ? u : len;  // NaN -> len
            u = u - 0.5f;
            u = std::max(u, 0.0f);
            ifloor_fract(u, i0, weight);
            i1 = std::min(i0 + 1, last);
            return;
        case TexWrap::ClampToBorder:
            u = s * len - 0.5f;
            u = std::clamp(u, -1.0f, len);
            ifloor_fract(u, i0, weight);
            i1 = i0 + 1;
            return;
        case TexWrap::MirroredRepeat:
            u = mirror(s) * len;
            u = u - 0.5f;
            ifloor_fract(u, i0, weight);
            i1 = i0 + 1;
            i0 = std::max(i0, 0);
            i1 = std::min(i1, last);
            return;
    }
}

}  // namespace texsample

SamplerState make_sampler(const TextureObject& tex, int first, int last, float unit_lod_bias) {
    SamplerState s;
    const TextureParams& p = tex.params;
    s.is_2d = tex.target == TextureTarget::Tex2D;
    s.wrap_s = p.wrap_s;
    s.wrap_t = p.wrap_t;
    s.min_filter = p.min_filter;
    s.mag_filter = p.mag_filter;
    auto simple = [](TexWrap w) { return w == TexWrap::Repeat || w == TexWrap::ClampToEdge; };
    s.fixed_point = simple(s.wrap_s) && (!s.is_2d || simple(s.wrap_t));
    s.first = first;
    s.last = last;
    for (int l = first; l <= last; ++l) {
        const TextureImage& im = tex.levels[l];
        s.level[l] = {im.texels.data(), im.width, im.height};
    }
    // Sampler LOD state as Mesa's state tracker and llvmpipe derive it.
    float min_lod = std::max(p.min_lod, 0.0f), max_lod = p.max_lod;
    if (max_lod < min_lod) std::swap(min_lod, max_lod);
    // The state tracker clamps the summed bias to [-16, 16] and rounds it to 1/256 steps.
    s.lod_bias = std::round(std::clamp(p.lod_bias + unit_lod_bias, -16.0f, 16.0f) * 256.0f) / 256.0f;
    s.min_lod = min_lod;
    s.max_lod = max_lod;
    if (!(max_lod > 0.0f)) {
        // No mipmapping when max_lod <= 0: keep the image part of the filter.
        s.min_filter = image_filter_linear(s.min_filter) ? TexFilter::Linear : TexFilter::Nearest;
    }
    if (is_mipmap_filter(s.min_filter) || image_filter_linear(s.min_filter) != (s.mag_filter == TexFilter::Linear)) {
        s.bias_nonzero = s.lod_bias != 0.0f;
        s.apply_min_lod = min_lod > 0.0f;
        s.apply_max_lod = max_lod < 15.0f;
    }
    // The border colour as the base format sees it.
    const TexBaseFormat base = tex.levels[first].base;
    std::array<float, 4> b;
    for (int c = 0; c < 4; ++c) b[c] = std::clamp(p.border_color[c], 0.0f, 1.0f);
    switch (base) {
        case TexBaseFormat::Alpha: s.border = {0, 0, 0, b[3]}; break;
        case TexBaseFormat::Luminance: s.border = {b[0], b[0], b[0], 1}; break;
        case TexBaseFormat::LuminanceAlpha: s.border = {b[0], b[0], b[0], b[3]}; break;
        case TexBaseFormat::Intensity: s.border = {b[0], b[0], b[0], b[0]}; break;
        case TexBaseFormat::RGB: s.border = {b[0], b[1], b[2], 1}; break;
        case TexBaseFormat::RGBA: s.border = b; break;
    }
    return s;
}

bool sampler_needs_lod(const SamplerState& s) {
    return mip_mode(s.min_filter) != 0 || image_filter_linear(s.min_filter) != (s.mag_filter == TexFilter::Linear);
}

float quad_rho2(const SamplerState& s, float s_tl, float t_tl, float s_tr, float t_tr, float s_bl, float t_bl) {
    const SamplerLevel& l = s.level[s.first];
    const float w = static_cast<float>(l.width), h = static_cast<float>(l.height);
    float ax = (s_tr - s_tl) * w, ay = (s_bl - s_tl) * w;
    ax = ax * ax;
    ay = ay * ay;
    if (s.is_2d) {
        float bx = (t_tr - t_tl) * h, by = (t_bl - t_tl) * h;
        bx = bx * bx;
        by = by * by;
        ax = ax + bx;
        ay = ay + by;
    }
    return std::max(ax, ay);
}

QuadLod select_lod(const SamplerState& s, float rho2) {
    QuadLod q;
    q.level0 = q.level1 = s.first;
    const int mip = mip_mode(s.min_filter);
    const bool min_ne_mag = image_filter_linear(s.min_filter) != (s.mag_filter == TexFilter::Linear);
    if (mip == 0 && !min_ne_mag) return q;
    int ipart = 0;
    float fpart = 0.0f;
    if (mip != 2 && !s.bias_nonzero && !s.apply_min_lod && !s.apply_max_lod) {
        // Nearest level straight from the exponent: round(log2(rho)).
        if (mip == 1) ipart = (texsample::float_exponent(rho2) + 1) >> 1;
        q.minify = rho2 > 1.0f;
    } else {
        float lod = texsample::fast_log2(rho2) * 0.5f;
        if (s.bias_nonzero) lod = lod + s.lod_bias;
        if (s.apply_max_lod) lod = std::min(lod, s.max_lod);
        if (s.apply_min_lod) lod = std::max(lod, s.min_lod);
        q.minify = lod > 0.0f;
        if (mip == 2) ifloor_fract(lod, ipart, fpart);
        else ipart = iround(lod);
    }
    if (mip == 1) {
        const long long l = static_cast<long long>(s.first) + ipart;
        q.level0 = q.level1 = static_cast<int>(std::clamp<long long>(l, s.first, s.last));
    } else if (mip == 2) {
        long long l0 = static_cast<long long>(s.first) + ipart;
        long long l1 = l0 + 1;
        if (l0 < s.first) { l0 = l1 = s.first; fpart = 0.0f; }
        if (l0 >= s.last) { l0 = l1 = s.last; fpart = 0.0f; }
        q.level0 = static_cast<int>(l0);
        q.level1 = static_cast<int>(l1);
        q.weight = fpart;
        q.weight8 = itrunc(fpart * 256.0f);
    }
    return q;
}

namespace {

// Which image filter and which levels a lookup uses (GL 1.5 section 3.8.8/3.8.9, as llvmpipe
// decides): shared by the lookup and by its description for the tracer.
struct LookupPlan {
    bool linear = false;
    int level0 = 0, level1 = 0;
    bool blend = false;  // between level0 and level1 (LINEAR_MIPMAP_* with a non-zero weight)
};

LookupPlan plan_lookup(const SamplerState& s, const QuadLod& lod) {
    const bool min_linear = image_filter_linear(s.min_filter);
    const bool mag_linear = s.mag_filter == TexFilter::Linear;
    LookupPlan p;
    p.linear = min_linear;
    int mip = mip_mode(s.min_filter);
    p.level0 = lod.level0;
    p.level1 = lod.level1;
    if (min_linear != mag_linear && !lod.minify) {
        p.linear = mag_linear;
        mip = 0;
    }
    if (mip == 0) p.level0 = s.first;
    p.blend = mip == 2 && (s.fixed_point ? lod.weight8 > 0 : lod.weight > 0.0f);
    return p;
}

}  // namespace

void sample_texture(const SamplerState& s, float sc, float tc, const QuadLod& lod, float out[4]) {
    const LookupPlan p = plan_lookup(s, lod);
    if (s.fixed_point) {
        std::uint8_t c0[4];
        sample_level_fixed(s, s.level[p.level0], p.linear, sc, tc, c0);
        if (p.blend) {
            std::uint8_t c1[4];
            sample_level_fixed(s, s.level[p.level1], p.linear, sc, tc, c1);
            for (int c = 0; c < 4; ++c) c0[c] = texsample::lerp8(c0[c], c1[c], lod.weight8);
        }
        for (int c = 0; c < 4; ++c) out[c] = ubyte_to_float_tex(c0[c]);
    } else {
        sample_level_float(s, s.level[p.level0], p.linear, sc, tc, out);
        if (p.blend) {
            float c1[4];
            sample_level_float(s, s.level[p.level1], p.linear, sc, tc, c1);
            for (int c = 0; c < 4; ++c) out[c] = lerpf(out[c], c1[c], lod.weight);
        }
    }
}

void describe_texture_lookup(const SamplerState& s, float sc, float tc, const QuadLod& lod, TextureLookup& out) {
    const LookupPlan p = plan_lookup(s, lod);
    out = TextureLookup{};
    out.fixed_point = s.fixed_point;
    out.linear = p.linear;
    out.level_weight = p.blend ? (s.fixed_point ? static_cast<float>(lod.weight8) / 256.0f : lod.weight) : 0.0f;
    const int levels[2] = {p.level0, p.level1};
    out.levels = p.blend ? 2 : 1;
    for (int k = 0; k < out.levels; ++k) {
        const SamplerLevel& l = s.level[levels[k]];
        LevelLookup& d = out.level[k];
        d.level = levels[k];
        int i[2], j[2] = {0, 0};
        if (!p.linear) {
            i[0] = s.fixed_point ? texsample::nearest_fixed(sc, l.width, s.wrap_s) : texsample::nearest_float(sc, l.width, s.wrap_s);
            if (s.is_2d)
                j[0] = s.fixed_point ? texsample::nearest_fixed(tc, l.height, s.wrap_t)
                                     : texsample::nearest_float(tc, l.height, s.wrap_t);
            d.count = 1;
        } else if (s.fixed_point) {
            int ws = 0, wt = 0;
            texsample::linear_fixed(sc, l.width, s.wrap_s, i[0], i[1], ws);
            if (s.is_2d) texsample::linear_fixed(tc, l.height, s.wrap_t, j[0], j[1], wt);
            d.weight_s = static_cast<float>(ws) / 256.0f;
            d.weight_t = static_cast<float>(wt) / 256.0f;
            d.count = s.is_2d ? 4 : 2;
        } else {
            texsample::linear_float(sc, l.width, s.wrap_s, i[0], i[1], d.weight_s);
            if (s.is_2d) texsample::linear_float(tc, l.height, s.wrap_t, j[0], j[1], d.weight_t);
            d.count = s.is_2d ? 4 : 2;
        }
        for (int n = 0; n < d.count; ++n) {
            TexelFetch& f = d.texel[n];
            f.i = i[n & 1];
            f.j = j[n >> 1];
            if (s.fixed_point) {
                std::uint8_t c8[4];
                fetch8(l, f.i, f.j, c8);
                for (int c = 0; c < 4; ++c) f.rgba[c] = ubyte_to_float_tex(c8[c]);
            } else {
                fetchf(s, l, f.i, f.j, f.rgba);
            }
        }
    }
}

}  // namespace fixpipe
