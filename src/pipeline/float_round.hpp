// Rounding of floats as the pipeline needs it, inline. Without SSE4.1 (x86-64's baseline is SSE2)
// std::floor and std::nearbyint are library calls, and the rasterizer and the texture sampler
// make several per triangle or per texel. These give the same results as the library functions
// for every float (NaN, infinities and signed zeros included) under the current rounding mode.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fixpipe {

// std::floor.
inline float floor_float(float x) {
#if defined(__SSE4_1__) || !defined(__SSE2__)
    return std::floor(x);
#else
    if (!(std::fabs(x) < 8388608.0f)) return x;  // 2^23 and beyond are integers (NaN, inf: as is)
    const float t = static_cast<float>(static_cast<std::int32_t>(x));  // truncated, exactly
    if (t > x) return t - 1.0f;
    return std::copysign(t, x);  // floor(-0) is -0
#endif
}

// std::nearbyint to a 64-bit integer, for |x| < 2^62: CVTSS2SI rounds by the MXCSR mode as
// nearbyint follows the current mode (round half to even by default).
inline std::int64_t round_to_int64(float x) {
#if defined(__SSE2__)
    return _mm_cvtss_si64(_mm_set_ss(x));
#else
    return static_cast<std::int64_t>(std::nearbyint(x));
#endif
}

}  // namespace fixpipe
