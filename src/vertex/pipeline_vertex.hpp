// The vertex as it travels from the vertex stage through assembly, clipping and rasterization:
// clip coordinates, window coordinates once projected, and the varyings the rasterizer
// interpolates.
#pragma once

#include <cstdint>

namespace fixpipe {

// Varying slots: 0..3 primary colour (RGBA). Texture coordinates and fog join later.
inline constexpr int kVaryingColor = 0;
inline constexpr int kMaxVaryings = 4;

// Clip-code bits, one per frustum plane, in the order the clipper visits them.
enum ClipBits : std::uint8_t {
    kClipRight = 1 << 0,   // x > w
    kClipLeft = 1 << 1,    // x < -w
    kClipTop = 1 << 2,     // y > w
    kClipBottom = 1 << 3,  // y < -w
    kClipNear = 1 << 4,    // z < -w
    kClipFar = 1 << 5,     // z > w
    kClipInvalid = 1 << 7, // a non-finite coordinate: primitives using it are dropped
};

struct PipelineVertex {
    float clip[4];
    float window[4];  // x, y (top-down), z in [n, f], 1/w
    float varying[kMaxVaryings];
    std::uint8_t clip_mask;
    bool edge_flag;
};

}  // namespace fixpipe
