#include "fragment/fog.hpp"

#include <cmath>

namespace fixpipe {

namespace {
float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
}  // namespace

FogParams make_fog_params(const FogState& cfg) {
    FogParams p;
    p.mode = cfg.mode;
    const float range = cfg.end - cfg.start;
    // end == start: GL leaves the factor undefined; a zero range gives the limit of an abrupt step.
    const float inv = range != 0.0f ? 1.0f / range : 0.0f;
    p.scale = -inv;
    p.bias = cfg.end * inv;
    if (cfg.mode == FogMode::Exp) p.exp_scale = cfg.density * static_cast<float>(1.0 / M_LN2);
    else p.exp_scale = cfg.density * static_cast<float>(std::sqrt(1.0 / M_LN2));
    for (int i = 0; i < 3; ++i) p.color[i] = cfg.color[i];
    return p;
}

float fog_factor(const FogParams& p, float c) {
    switch (p.mode) {
        case FogMode::Linear: return clamp01(c * p.scale + p.bias);
        case FogMode::Exp: return clamp01(std::exp2(-(c * p.exp_scale)));
        case FogMode::Exp2: {
            const float t = c * p.exp_scale;
            return clamp01(std::exp2(-(t * t)));
        }
    }
    return 1.0f;
}

void apply_fog(const FogParams& p, float* const rgb[3], const float* c, int n) {
    for (int i = 0; i < n; ++i) {
        const float f = fog_factor(p, c[i]);
        for (int k = 0; k < 3; ++k) rgb[k][i] = f * rgb[k][i] + (1.0f - f) * p.color[k];
    }
}

}  // namespace fixpipe
