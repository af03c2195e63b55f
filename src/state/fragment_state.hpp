// Typed state of the per-fragment operations and the rasterization features around them:
// blending, alpha test, stencil, logic op, fog, polygon offset, stipple, user clip planes.
// The API layer (api/gl_fragment.cpp) decodes GL enums into these; nothing below src/api sees a
// GLenum.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "state/gl_types.hpp"
#include "state/limits.hpp"

namespace fixpipe {

// GL 1.5 table 4.2, in that order.
enum class BlendFactor : std::uint8_t {
    Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha, DstAlpha,
    OneMinusDstAlpha, SrcAlphaSaturate, ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha
};
enum class BlendEquation : std::uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

// Same order as GL_CLEAR .. GL_SET (0x1500..0x150F).
enum class LogicOp : std::uint8_t {
    Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted,
    OrInverted, Nand, Set
};

enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

enum class FogMode : std::uint8_t { Linear, Exp, Exp2 };
enum class FogSource : std::uint8_t { FragmentDepth, FogCoordinate };

// The enable flags of GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST and GL_FOG are Context's
// blend_enabled, alpha_test_enabled, stencil_test_enabled and fog_enabled.
struct BlendState {
    BlendFactor src_rgb = BlendFactor::One, dst_rgb = BlendFactor::Zero;
    BlendFactor src_alpha = BlendFactor::One, dst_alpha = BlendFactor::Zero;
    BlendEquation eq_rgb = BlendEquation::Add, eq_alpha = BlendEquation::Add;
    std::array<float, 4> color{0, 0, 0, 0};  // GL_BLEND_COLOR, clamped to [0, 1]
};

struct AlphaTestState {
    CompareFunc func = CompareFunc::Always;
    float ref = 0.0f;  // clamped to [0, 1]
};

struct StencilFace {
    CompareFunc func = CompareFunc::Always;
    int ref = 0;
    std::uint32_t value_mask = 0xFFu;  // all ones in the 8 stencil bits, as Mesa reports it
    std::uint32_t write_mask = 0xFFu;
    StencilOp fail = StencilOp::Keep, zfail = StencilOp::Keep, zpass = StencilOp::Keep;
};

struct StencilState {
    StencilFace front, back;
    int clear_value = 0;
};

struct LogicOpState {
    bool enabled = false;  // GL_COLOR_LOGIC_OP
    LogicOp op = LogicOp::Copy;
};

struct FogState {
    FogMode mode = FogMode::Exp;
    FogSource source = FogSource::FragmentDepth;
    float density = 1.0f, start = 0.0f, end = 1.0f;
    std::array<float, 4> color{0, 0, 0, 0};  // clamped to [0, 1]
};

struct PolygonOffsetState {
    float factor = 0.0f, units = 0.0f;
    // GL_POLYGON_OFFSET_FILL / LINE / POINT are the capability flags in Context.
};

struct StippleState {
    static std::array<std::uint32_t, 32> all_ones() { std::array<std::uint32_t, 32> a; a.fill(0xFFFFFFFFu); return a; }
    bool line_enabled = false;
    int line_factor = 1;              // clamped to [1, 256]
    std::uint16_t line_pattern = 0xFFFF;
    bool polygon_enabled = false;
    std::array<std::uint32_t, 32> polygon_pattern = all_ones();  // row 0 = bottom row of the window, bit i: x % 32 == i drawn
};

struct ClipPlaneState {
    // Planes in eye coordinates (transformed by the inverse modelview at glClipPlane time).
    std::array<std::array<double, 4>, limits::kMaxClipPlanes> plane{};
    std::array<bool, limits::kMaxClipPlanes> enabled{};
};

// The current raster position (GL 1.5 section 2.13) and pixel-rectangle state (3.6).
struct RasterPosState {
    bool valid = true;
    float window_gl[4] = {0, 0, 0, 1};  // x, y (GL window coordinates, y up), z in [0, 1], clip w
    float distance = 0.0f;
    std::array<float, 4> color{1, 1, 1, 1};
    std::array<std::array<float, 4>, limits::kTextureUnits> texcoord{{{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};
};

// GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A (0x0C70..0x0C79), in that order.
inline constexpr int kPixelMapCount = 10;
inline constexpr int kMaxPixelMapTable = 256;

struct PixelTransferState {
    float scale[4] = {1, 1, 1, 1}, bias[4] = {0, 0, 0, 0};  // RGBA
    float depth_scale = 1.0f, depth_bias = 0.0f;
    bool map_color = false, map_stencil = false;
    int index_shift = 0, index_offset = 0;
    float zoom_x = 1.0f, zoom_y = 1.0f;
    std::array<std::vector<float>, kPixelMapCount> maps{std::vector<float>{0.0f}, std::vector<float>{0.0f},
        std::vector<float>{0.0f}, std::vector<float>{0.0f}, std::vector<float>{0.0f}, std::vector<float>{0.0f},
        std::vector<float>{0.0f}, std::vector<float>{0.0f}, std::vector<float>{0.0f}, std::vector<float>{0.0f}};
};

// Point parameters (GL 1.5 section 3.3).
struct PointParamState {
    float size_min = 0.0f, size_max = 255.0f;  // GL_POINT_SIZE_MIN / MAX (max: the largest supported size)
    float fade_threshold = 1.0f;               // GL_POINT_FADE_THRESHOLD_SIZE (recorded; llvmpipe applies no fade)
    float attenuation[3] = {1.0f, 0.0f, 0.0f}; // GL_POINT_DISTANCE_ATTENUATION
};

struct FragmentOpsState {
    BlendState blend;
    AlphaTestState alpha;
    StencilState stencil;
    LogicOpState logic;
    FogState fog;
    PolygonOffsetState offset;
    StippleState stipple;
    ClipPlaneState clip;
    float current_fog_coord = 0.0f;  // glFogCoord (GL 1.5 table 6.5)
    RasterPosState raster_pos;
    PointParamState point;
    PixelTransferState pixel;
};

}  // namespace fixpipe
