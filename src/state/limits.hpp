// Implementation limits, chosen to equal what Mesa 22.3 reports for its llvmpipe OSMesa contexts, so
// that programs that size their data from glGet see the same numbers on both.
#pragma once

namespace fixpipe::limits {

inline constexpr int kModelviewStackDepth = 32;
inline constexpr int kProjectionStackDepth = 32;
inline constexpr int kTextureStackDepth = 10;
inline constexpr int kTextureUnits = 4;  // fixed-function units exposed by fixpipe
inline constexpr int kMaxViewportDim = 16384;
inline constexpr int kMaxFramebufferDim = 16384;  // OSMESA_MAX_WIDTH / HEIGHT
inline constexpr int kSubpixelBits = 8;           // llvmpipe's FIXED_ORDER
inline constexpr float kMaxPointSize = 255.0f;
inline constexpr float kMaxLineWidth = 255.0f;
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 8;
inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxNameStackDepth = 64;
inline constexpr int kMaxListNesting = 64;
inline constexpr int kMaxEvalOrder = 30;
inline constexpr int kMaxTextureSize = 16384;

// Immediate-mode vertices are collected into a batch of this many vertices; a full batch is sent
// down the pipeline without waiting for glEnd.
inline constexpr int kVertexBatchSize = 4096;

}  // namespace fixpipe::limits
