// The vertex as it travels from the vertex stage through assembly, clipping and rasterization:
// clip coordinates, window coordinates once projected, and the varyings the rasterizer
// interpolates.
#pragma once

#include <cstdint>

#include "state/limits.hpp"

namespace fixpipe {

// Varying slots. A batch interpolates only the slots its state needs (VaryingSet).
inline constexpr int kVaryingColor = 0;      // primary colour RGBA (lit or current colour)
inline constexpr int kVaryingSecondary = 4;  // secondary colour RGBA (separate specular, glSecondaryColor)
inline constexpr int kVaryingTexcoord = 8;   // texture unit u: slots 8 + 4u .. 11 + 4u (s, t, r, q)
inline constexpr int kVaryingFog = kVaryingTexcoord + 4 * limits::kTextureUnits;  // fog coordinate
inline constexpr int kMaxVaryings = kVaryingFog + 1;
// The slots flat shading holds at the provoking vertex's value: primary and secondary colour.
inline constexpr std::uint32_t kFlatShadedSlots = 0xFFu;

// Which varying slots a batch carries, as a compact list the inner loops walk.
struct VaryingSet {
    std::uint8_t slot[kMaxVaryings];
    int count = 0;
    void add(int first, int n) { for (int i = 0; i < n; ++i) slot[count++] = static_cast<std::uint8_t>(first + i); }
};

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
    // Two-sided lighting: back-face primary and secondary colour; the rasterizer copies them
    // into the colour slots of back-facing primitives.
    float back_color[8];
    float eye[4];  // eye coordinates (user clip planes, fog distance)
    std::uint8_t clip_mask;
    bool edge_flag;
};

}  // namespace fixpipe
