// Fog (GL 1.5 section 3.10): a factor f from the interpolated fog coordinate c, per fragment,
// then C' = f*C + (1-f)*Cfog for R, G, B. Arithmetic as Mesa's fixed-function fragment program
// does it (see docs/fragment-operations.md for how that was established).
#pragma once

#include "state/fragment_state.hpp"

namespace fixpipe {

// The constants the per-fragment code uses, precomputed per batch.
struct FogParams {
    FogMode mode = FogMode::Exp;
    float scale = 0.0f, bias = 0.0f;  // LINEAR: f = c*scale + bias with scale = -1/(end-start), bias = end/(end-start)
    float exp_scale = 0.0f;           // EXP: density/ln 2;  EXP2: density*sqrt(1/ln 2)
    float color[3] = {0, 0, 0};
    bool operator==(const FogParams&) const = default;
};

FogParams make_fog_params(const FogState& fog);
float fog_factor(const FogParams& p, float c);  // clamped to [0, 1]

// Apply fog to n fragments: rgb[3][...] in place, coordinate c[...].
void apply_fog(const FogParams& p, float* const rgb[3], const float* c, int n);

}  // namespace fixpipe
