// Typed pipeline state. The API layer decodes GL enums into these once; no stage below src/api
// looks at a GLenum again.
#pragma once

#include <cstdint>

namespace fixpipe {

// Same order as GL_POINTS .. GL_POLYGON (0..9), so the API can decode by range check.
enum class PrimitiveMode : std::uint8_t {
    Points, Lines, LineLoop, LineStrip, Triangles, TriangleStrip, TriangleFan, Quads, QuadStrip, Polygon
};
// Same order as GL_NEVER .. GL_ALWAYS (0x200..0x207).
enum class CompareFunc : std::uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class PolygonMode : std::uint8_t { Point, Line, Fill };
enum class FaceSet : std::uint8_t { Front, Back, FrontAndBack };
enum class ShadeModel : std::uint8_t { Flat, Smooth };
enum class MatrixMode : std::uint8_t { Modelview, Projection, Texture };

// Byte layouts of the caller's colour buffer (OSMESA_RGBA ...).
enum class ColorFormat : std::uint8_t { RGBA, BGRA, ARGB, RGB, BGR };
// Depth/stencil storage as llvmpipe picks it from the requested bits (rules section 4).
enum class DepthFormat : std::uint8_t { None, Z16, Z24X8, Z24S8 };

inline bool compare(CompareFunc f, std::uint32_t fragment, std::uint32_t stored) {
    switch (f) {
        case CompareFunc::Never: return false;
        case CompareFunc::Less: return fragment < stored;
        case CompareFunc::Equal: return fragment == stored;
        case CompareFunc::LessEqual: return fragment <= stored;
        case CompareFunc::Greater: return fragment > stored;
        case CompareFunc::NotEqual: return fragment != stored;
        case CompareFunc::GreaterEqual: return fragment >= stored;
        case CompareFunc::Always: return true;
    }
    return false;
}

}  // namespace fixpipe
