#include "fragment/texture_env.hpp"

#include "fragment/fragment_probe.hpp"

#include <algorithm>
#include <bit>

namespace fixpipe {

CombineSetup derive_combine(const TexEnvState& env, TexBaseFormat base) {
    CombineSetup c;
    c.color = env.color;
    if (env.mode == TexEnvMode::Combine) {
        c.rgb = env.combine_rgb;
        c.alpha = env.combine_alpha;
        c.source_rgb = env.source_rgb;
        c.source_alpha = env.source_alpha;
        c.operand_rgb = env.operand_rgb;
        c.operand_alpha = env.operand_alpha;
        c.rgb_scale = env.rgb_scale;
        c.alpha_scale = env.alpha_scale;
        return c;
    }
    using S = CombineSource;
    using O = CombineOperand;
    using F = CombineFunc;
    c.source_rgb = {S::Texture, S::Previous, S::Constant};
    c.source_alpha = {S::Texture, S::Previous, S::Constant};
    c.operand_rgb = {O::SrcColor, O::SrcColor, O::SrcAlpha};
    c.operand_alpha = {O::SrcAlpha, O::SrcAlpha, O::SrcAlpha};
    // Channels the base format lacks come from the previous stage.
    switch (base) {
        case TexBaseFormat::Alpha: c.source_rgb[0] = S::Previous; break;
        case TexBaseFormat::Luminance: case TexBaseFormat::RGB: c.source_alpha[0] = S::Previous; break;
        default: break;
    }
    F mode_rgb = F::Modulate, mode_a = F::Modulate;
    switch (env.mode) {
        case TexEnvMode::Replace:
        case TexEnvMode::Modulate: {
            const F m = env.mode == TexEnvMode::Replace ? F::Replace : F::Modulate;
            mode_rgb = base == TexBaseFormat::Alpha ? F::Replace : m;
            mode_a = m;
            break;
        }
        case TexEnvMode::Decal:
            mode_rgb = F::Interpolate;
            mode_a = F::Replace;
            c.source_alpha[0] = S::Previous;
            switch (base) {
                case TexBaseFormat::Alpha: case TexBaseFormat::Luminance: case TexBaseFormat::LuminanceAlpha:
                case TexBaseFormat::Intensity:
                    c.source_rgb[0] = S::Previous;  // undefined in the spec: Mesa passes the colour through
                    break;
                case TexBaseFormat::RGB: mode_rgb = F::Replace; break;
                case TexBaseFormat::RGBA: c.source_rgb[2] = S::Texture; break;
            }
            break;
        case TexEnvMode::Blend:
            mode_rgb = F::Interpolate;
            mode_a = F::Modulate;
            if (base == TexBaseFormat::Alpha) {
                mode_rgb = F::Replace;
            } else {
                if (base == TexBaseFormat::Intensity) {
                    mode_a = F::Interpolate;
                    c.source_alpha[0] = S::Constant;
                    c.operand_alpha[2] = O::SrcAlpha;
                }
                c.source_rgb[2] = S::Texture;
                c.source_alpha[2] = S::Texture;
                c.source_rgb[0] = S::Constant;
                c.operand_rgb[2] = O::SrcColor;
            }
            break;
        case TexEnvMode::Add:
            mode_rgb = base == TexBaseFormat::Alpha ? F::Replace : F::Add;
            mode_a = base == TexBaseFormat::Intensity ? F::Add : F::Modulate;
            break;
        case TexEnvMode::Combine: break;
    }
    c.rgb = c.source_rgb[0] != S::Previous ? mode_rgb : F::Replace;
    c.alpha = c.source_alpha[0] != S::Previous ? mode_a : F::Replace;
    return c;
}

namespace {

const float* source_value(CombineSource s, const float tex[4], const float prev[4], const float primary[4],
                          const float* const units[], const float constant[4]) {
    switch (s) {
        case CombineSource::Texture: return tex;
        case CombineSource::Constant: return constant;
        case CombineSource::PrimaryColor: return primary;
        case CombineSource::Previous: return prev;
        case CombineSource::Texture0: case CombineSource::Texture1: case CombineSource::Texture2:
        case CombineSource::Texture3: {
            const float* t = units[static_cast<int>(s) - static_cast<int>(CombineSource::Texture0)];
            return t ? t : prev;
        }
    }
    return prev;
}

// one: the constant of the ONE_MINUS operands (1; 0.5 when ADD_SIGNED's -0.5 is folded into it).
void operand_value(CombineOperand op, const float* v, float out[4], float one = 1.0f) {
    switch (op) {
        case CombineOperand::SrcColor: for (int c = 0; c < 4; ++c) out[c] = v[c]; break;
        case CombineOperand::OneMinusSrcColor: for (int c = 0; c < 4; ++c) out[c] = one - v[c]; break;
        case CombineOperand::SrcAlpha: for (int c = 0; c < 4; ++c) out[c] = v[3]; break;
        case CombineOperand::OneMinusSrcAlpha: for (int c = 0; c < 4; ++c) out[c] = one - v[3]; break;
    }
}

bool one_minus(CombineOperand op) { return op == CombineOperand::OneMinusSrcColor || op == CombineOperand::OneMinusSrcAlpha; }

// Evaluates one combine function of a unit with its sources and operands. ADD_SIGNED is
// (arg0 - 0.5) + arg1; when arg0 is a ONE_MINUS operand Mesa's compiler folds the constants,
// giving (0.5 - x) + arg1.
void evaluate(CombineFunc f, const std::array<CombineSource, 3>& src, const std::array<CombineOperand, 3>& op,
              const float tex[4], const float prev[4], const float primary[4], const float* const units[],
              const float constant[4], float out[4]);

int arg_count(CombineFunc f) {
    switch (f) {
        case CombineFunc::Replace: return 1;
        case CombineFunc::Interpolate: return 3;
        default: return 2;
    }
}

bool needs_saturate(CombineFunc f) {
    return !(f == CombineFunc::Replace || f == CombineFunc::Modulate || f == CombineFunc::Interpolate);
}

// Result of one combine function on 4-vectors of arguments.
void combine(CombineFunc f, const float a[3][4], float out[4]) {
    for (int c = 0; c < 4; ++c) {
        switch (f) {
            case CombineFunc::Replace: out[c] = a[0][c]; break;
            case CombineFunc::Modulate: out[c] = a[0][c] * a[1][c]; break;
            case CombineFunc::Add: out[c] = a[0][c] + a[1][c]; break;
            // Mesa's shader compiler moves the constant next to the first argument.
            case CombineFunc::AddSigned: out[c] = (a[0][c] + -0.5f) + a[1][c]; break;
            case CombineFunc::Interpolate: out[c] = a[0][c] * a[2][c] + a[1][c] * (1.0f - a[2][c]); break;
            case CombineFunc::Subtract: out[c] = a[0][c] - a[1][c]; break;
            case CombineFunc::Dot3Rgb:
            case CombineFunc::Dot3Rgba: {
                float x[3], y[3];
                for (int k = 0; k < 3; ++k) {
                    x[k] = a[0][k] * 2.0f + -1.0f;
                    y[k] = a[1][k] * 2.0f + -1.0f;
                }
                out[c] = (x[0] * y[0] + x[1] * y[1]) + x[2] * y[2];
                break;
            }
        }
    }
}

float saturate(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

void evaluate(CombineFunc f, const std::array<CombineSource, 3>& src, const std::array<CombineOperand, 3>& op,
              const float tex[4], const float prev[4], const float primary[4], const float* const units[],
              const float constant[4], float out[4]) {
    float args[3][4];
    const int n = arg_count(f);
    const bool folded = f == CombineFunc::AddSigned && one_minus(op[0]);
    for (int k = 0; k < n; ++k)
        operand_value(op[k], source_value(src[k], tex, prev, primary, units, constant), args[k],
                      folded && k == 0 ? 0.5f : 1.0f);
    if (folded) {
        for (int c = 0; c < 4; ++c) out[c] = args[0][c] + args[1][c];
        return;
    }
    combine(f, args, out);
}

}  // namespace

void apply_combine(const CombineSetup& c, const float tex[4], const float prev[4], const float primary[4],
                   const float* const units[], float out[4]) {
    float rgb[4], alpha[4];
    evaluate(c.rgb, c.source_rgb, c.operand_rgb, tex, prev, primary, units, c.color.data(), rgb);
    if (c.rgb == CombineFunc::Dot3Rgba) {
        for (int k = 0; k < 4; ++k) alpha[k] = rgb[k];
    } else {
        evaluate(c.alpha, c.source_alpha, c.operand_alpha, tex, prev, primary, units, c.color.data(), alpha);
        if (needs_saturate(c.alpha)) alpha[3] = saturate(alpha[3]);
    }
    if (needs_saturate(c.rgb)) for (int k = 0; k < 3; ++k) rgb[k] = saturate(rgb[k]);
    if (c.rgb == CombineFunc::Dot3Rgba) alpha[3] = rgb[0];
    out[0] = rgb[0];
    out[1] = rgb[1];
    out[2] = rgb[2];
    out[3] = alpha[3];
    if (c.rgb_scale != 1.0f || c.alpha_scale != 1.0f) {
        for (int k = 0; k < 3; ++k) out[k] = saturate(out[k] * c.rgb_scale);
        out[3] = saturate(out[3] * c.alpha_scale);
    }
}

namespace {

// The unit's projected texture coordinates at pixel (x, row): the interpolated s, t divided by q
// (multiplied by 1/q, as the shader's projection does).
struct Coord { float s, t; };

Coord coord_at(const FragmentSpan& span, int slot, float x, float y) {
    const float w = 1.0f / span.w_plane.at(x, y);  // as interpolate_span computes the pixel's own values
    const float s = span.planes[slot].at(x, y) * w;
    const float t = span.planes[slot + 1].at(x, y) * w;
    const float q = span.planes[slot + 3].at(x, y) * w;
    const float rq = 1.0f / q;
    return {s * rq, t * rq};
}


// The level-of-detail decision for the 2x2 quad whose left column is quad_x, in the span's row pair.
QuadLod quad_lod(const TextureUnitStage& u, const FragmentSpan& span, int slot, int quad_x, float qy, float* rho2_out) {
    float rho2 = 0.0f;
    // Constant coordinates (planes without slope: flat or unchanging values) have no derivatives;
    // otherwise difference the quad's pixels.
    auto flat_plane = [&](int k) { return span.planes[k].dadx == 0.0f && span.planes[k].dady == 0.0f; };
    if (span.planes && !(flat_plane(slot) && flat_plane(slot + 1) && flat_plane(slot + 3))) {
        const float qx = static_cast<float>(quad_x);
        const Coord tl = coord_at(span, slot, qx, qy), tr = coord_at(span, slot, qx + 1.0f, qy),
                    bl = coord_at(span, slot, qx, qy + 1.0f);
        rho2 = quad_rho2(u.sampler, tl.s, tl.t, tr.s, tr.t, bl.s, bl.t);
    }
    if (rho2_out) *rho2_out = rho2;
    return select_lod(u.sampler, rho2);
}

}  // namespace

void apply_texturing(const TextureStage& stage, const FragmentSpan& span, std::uint64_t mask,
                     float rgba[4][FragmentSpan::kMaxLength], TexturingProbe* probe) {
    static thread_local float texel[limits::kTextureUnits][FragmentSpan::kMaxLength][4];
    for (int k = 0; k < stage.count; ++k) {
        const TextureUnitStage& u = stage.units[k];
        const int slot = kVaryingTexcoord + 4 * u.unit;
        const bool lod = sampler_needs_lod(u.sampler);
        int quad_x = -1;
        QuadLod q;
        const float qy = static_cast<float>(span.row & ~1);
        for (std::uint64_t m = mask; m; m &= m - 1) {
            const int i = std::countr_zero(m);
            const float rq = 1.0f / span.varying[slot + 3][i];
            const float sc = span.varying[slot][i] * rq, tc = span.varying[slot + 1][i] * rq;
            if (lod && ((span.x + i) & ~1) != quad_x) {
                quad_x = (span.x + i) & ~1;
                q = quad_lod(u, span, slot, quad_x, qy, nullptr);
            }
            sample_texture(u.sampler, sc, tc, q, texel[k][i]);
        }
        // The tracer's one-pixel span (fragment 0): the same values, and what the lookup read.
        // Outside the loops, so that untraced spans test `probe` once per unit, not per fragment.
        if (probe && (mask & 1u)) {
            TextureUnitProbe& p = probe->unit[k];
            p.unit = u.unit;
            for (int c = 0; c < 4; ++c) p.coord[c] = span.varying[slot + c][0];
            p.s = span.varying[slot][0] / span.varying[slot + 3][0];
            p.t = span.varying[slot + 1][0] / span.varying[slot + 3][0];
            p.has_lod = lod;
            if (lod) p.lod = quad_lod(u, span, slot, span.x & ~1, qy, &p.rho2);
            for (int c = 0; c < 4; ++c) p.texel[c] = texel[k][0][c];
            describe_texture_lookup(u.sampler, p.s, p.t, p.lod, p.lookup);
        }
    }
    if (probe) probe->count = stage.count;
    const float* units[limits::kTextureUnits] = {};
    float traced_prev[4] = {0, 0, 0, 0};  // the tracer's fragment 0 before the environments
    if (probe) for (int c = 0; c < 4; ++c) traced_prev[c] = rgba[c][0];
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        const float primary[4] = {span.varying[kVaryingColor][i], span.varying[kVaryingColor + 1][i],
                                  span.varying[kVaryingColor + 2][i], span.varying[kVaryingColor + 3][i]};
        float prev[4] = {rgba[0][i], rgba[1][i], rgba[2][i], rgba[3][i]};
        for (int k = 0; k < stage.count; ++k) units[stage.units[k].unit] = texel[k][i];
        for (int k = 0; k < stage.count; ++k) {
            float out[4];
            apply_combine(stage.units[k].env, texel[k][i], prev, primary, units, out);
            for (int c = 0; c < 4; ++c) prev[c] = out[c];
        }
        for (int c = 0; c < 4; ++c) rgba[c][i] = prev[c];
    }
    // The tracer: each unit's environment result for fragment 0, by the same calls again.
    if (probe && (mask & 1u)) {
        const float primary[4] = {span.varying[kVaryingColor][0], span.varying[kVaryingColor + 1][0],
                                  span.varying[kVaryingColor + 2][0], span.varying[kVaryingColor + 3][0]};
        for (int k = 0; k < stage.count; ++k) units[stage.units[k].unit] = texel[k][0];
        for (int k = 0; k < stage.count; ++k) {
            apply_combine(stage.units[k].env, texel[k][0], traced_prev, primary, units, probe->unit[k].env_result);
            for (int c = 0; c < 4; ++c) traced_prev[c] = probe->unit[k].env_result[c];
        }
    }
}

void texture_levels(const TextureUnitStage& u, const FragmentSpan& span, std::uint64_t mask, float level[]) {
    const int slot = kVaryingTexcoord + 4 * u.unit;
    const float qy = static_cast<float>(span.row & ~1);
    for (std::uint64_t m = mask; m; m &= m - 1) {
        const int i = std::countr_zero(m);
        if (!sampler_needs_lod(u.sampler)) { level[i] = static_cast<float>(u.sampler.first); continue; }
        const QuadLod q = quad_lod(u, span, slot, (span.x + i) & ~1, qy, nullptr);
        const float w = u.sampler.fixed_point ? static_cast<float>(q.weight8) / 256.0f : q.weight;
        level[i] = static_cast<float>(q.level0) + (q.level1 != q.level0 ? w : 0.0f);
    }
}

}  // namespace fixpipe
