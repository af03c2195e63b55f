// Unit tests of the aliased point rule (src/raster/point_rules.hpp).
//
// Every expected rectangle below was RECORDED from Mesa 22.3 llvmpipe (Debian 12 libosmesa6,
// GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1): one GL_POINTS vertex of the given
// glPointSize in a 32x32 OSMesa RGBA buffer, identity matrices, the lit pixels read back (always a
// full rectangle). Coordinates are window coordinates with y DOWN, as the rasterizer sees them.
// The randomized cross-check (45,000 random points, 0 mismatches) lives outside the repository.
#include <doctest/doctest.h>

#include <vector>

#include "raster/point_rules.hpp"

using fixpipe::raster::PixelRect;
using fixpipe::raster::aliased_point_rect;
using fixpipe::raster::aliased_point_width;

namespace {

struct PointCase {
    float x, y, size;
    PixelRect rect;   // half-open [x0,x1) x [y0,y1)
};

// Recorded from Mesa (see the file comment).
const std::vector<PointCase> kPointCases = {
    {0x1.4p+3, 0x1.4p+4, 1.0f, {10, 19, 11, 20}},
    {0x1.5p+3, 0x1.48p+4, 1.0f, {10, 20, 11, 21}},
    {0x1.48p+3, 0x1.4cp+4, 1.0f, {10, 20, 11, 21}},
    {0x1.568p+3, 0x1.44cp+4, 1.0f, {10, 20, 11, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 1.0f, {16, 16, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 1.0f, {15, 16, 16, 17}},
    {0x1.4p+3, 0x1.4p+4, 1.5f, {10, 19, 11, 20}},
    {0x1.5p+3, 0x1.48p+4, 1.5f, {10, 20, 11, 21}},
    {0x1.48p+3, 0x1.4cp+4, 1.5f, {10, 20, 11, 21}},
    {0x1.568p+3, 0x1.44cp+4, 1.5f, {10, 20, 11, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 1.5f, {16, 16, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 1.5f, {15, 16, 16, 17}},
    {0x1.4p+3, 0x1.4p+4, 2.0f, {9, 19, 11, 21}},
    {0x1.5p+3, 0x1.48p+4, 2.0f, {10, 19, 12, 21}},
    {0x1.48p+3, 0x1.4cp+4, 2.0f, {9, 20, 11, 22}},
    {0x1.568p+3, 0x1.44cp+4, 2.0f, {10, 19, 12, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 2.0f, {15, 15, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 2.0f, {15, 15, 17, 17}},
    {0x1.4p+3, 0x1.4p+4, 2.5f, {9, 19, 11, 21}},
    {0x1.5p+3, 0x1.48p+4, 2.5f, {10, 19, 12, 21}},
    {0x1.48p+3, 0x1.4cp+4, 2.5f, {9, 20, 11, 22}},
    {0x1.568p+3, 0x1.44cp+4, 2.5f, {10, 19, 12, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 2.5f, {15, 15, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 2.5f, {15, 15, 17, 17}},
    {0x1.4p+3, 0x1.4p+4, 3.0f, {9, 18, 12, 21}},
    {0x1.5p+3, 0x1.48p+4, 3.0f, {9, 19, 12, 22}},
    {0x1.48p+3, 0x1.4cp+4, 3.0f, {9, 19, 12, 22}},
    {0x1.568p+3, 0x1.44cp+4, 3.0f, {9, 19, 12, 22}},
    {0x1.fffp+3, 0x1.0008p+4, 3.0f, {15, 15, 18, 18}},
    {0x1.fp+3, 0x1.07f8p+4, 3.0f, {14, 15, 17, 18}},
    {0x1.4p+3, 0x1.4p+4, 4.0f, {8, 18, 12, 22}},
    {0x1.5p+3, 0x1.48p+4, 4.0f, {9, 18, 13, 22}},
    {0x1.48p+3, 0x1.4cp+4, 4.0f, {8, 19, 12, 23}},
    {0x1.568p+3, 0x1.44cp+4, 4.0f, {9, 18, 13, 22}},
    {0x1.fffp+3, 0x1.0008p+4, 4.0f, {14, 14, 18, 18}},
    {0x1.fp+3, 0x1.07f8p+4, 4.0f, {14, 14, 18, 18}},
    {0x1.4p+3, 0x1.4p+4, 7.5f, {7, 16, 14, 23}},
    {0x1.5p+3, 0x1.48p+4, 7.5f, {7, 17, 14, 24}},
    {0x1.48p+3, 0x1.4cp+4, 7.5f, {7, 17, 14, 24}},
    {0x1.568p+3, 0x1.44cp+4, 7.5f, {7, 17, 14, 24}},
    {0x1.fffp+3, 0x1.0008p+4, 7.5f, {13, 13, 20, 20}},
    {0x1.fp+3, 0x1.07f8p+4, 7.5f, {12, 13, 19, 20}},
    {0x1.4p+3, 0x1.4p+4, 8.0f, {6, 16, 14, 24}},
    {0x1.5p+3, 0x1.48p+4, 8.0f, {7, 16, 15, 24}},
    {0x1.48p+3, 0x1.4cp+4, 8.0f, {6, 17, 14, 25}},
    {0x1.568p+3, 0x1.44cp+4, 8.0f, {7, 16, 15, 24}},
    {0x1.fffp+3, 0x1.0008p+4, 8.0f, {12, 12, 20, 20}},
    {0x1.fp+3, 0x1.07f8p+4, 8.0f, {12, 12, 20, 20}},
    {0x1.4p+3, 0x1.4p+4, 1.4f, {10, 19, 11, 20}},
    {0x1.5p+3, 0x1.48p+4, 1.4f, {10, 20, 11, 21}},
    {0x1.48p+3, 0x1.4cp+4, 1.4f, {10, 20, 11, 21}},
    {0x1.568p+3, 0x1.44cp+4, 1.4f, {10, 20, 11, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 1.4f, {16, 16, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 1.4f, {15, 16, 16, 17}},
    {0x1.4p+3, 0x1.4p+4, 1.6f, {9, 19, 11, 21}},
    {0x1.5p+3, 0x1.48p+4, 1.6f, {10, 19, 12, 21}},
    {0x1.48p+3, 0x1.4cp+4, 1.6f, {9, 20, 11, 22}},
    {0x1.568p+3, 0x1.44cp+4, 1.6f, {10, 19, 12, 21}},
    {0x1.fffp+3, 0x1.0008p+4, 1.6f, {15, 15, 17, 17}},
    {0x1.fp+3, 0x1.07f8p+4, 1.6f, {15, 15, 17, 17}},
    {0x1.4p+3, 0x1.4p+4, 2.6f, {9, 18, 12, 21}},
    {0x1.5p+3, 0x1.48p+4, 2.6f, {9, 19, 12, 22}},
    {0x1.48p+3, 0x1.4cp+4, 2.6f, {9, 19, 12, 22}},
    {0x1.568p+3, 0x1.44cp+4, 2.6f, {9, 19, 12, 22}},
    {0x1.fffp+3, 0x1.0008p+4, 2.6f, {15, 15, 18, 18}},
    {0x1.fp+3, 0x1.07f8p+4, 2.6f, {14, 15, 17, 18}},
    {0x1.4p+3, 0x1.4p+4, 5.0f, {8, 17, 13, 22}},
    {0x1.5p+3, 0x1.48p+4, 5.0f, {8, 18, 13, 23}},
    {0x1.48p+3, 0x1.4cp+4, 5.0f, {8, 18, 13, 23}},
    {0x1.568p+3, 0x1.44cp+4, 5.0f, {8, 18, 13, 23}},
    {0x1.fffp+3, 0x1.0008p+4, 5.0f, {14, 14, 19, 19}},
    {0x1.fp+3, 0x1.07f8p+4, 5.0f, {13, 14, 18, 19}},
};

}  // namespace

TEST_CASE("aliased points cover exactly Mesa's rectangle (sizes 1..8, fractional positions)")
{
    for (const PointCase& c : kPointCases) {
        CAPTURE(c.x);
        CAPTURE(c.y);
        CAPTURE(c.size);
        const PixelRect r = aliased_point_rect(c.x, c.y, c.size);
        CHECK(r.x0 == c.rect.x0);
        CHECK(r.y0 == c.rect.y0);
        CHECK(r.x1 == c.rect.x1);
        CHECK(r.y1 == c.rect.y1);
    }
}

TEST_CASE("point size rounds halves down, and a boundary centre goes right in x and up in y")
{
    // From the recorded cases: 1.5 -> 1, 2.5 -> 2, 1.6 -> 2, 2.6 -> 3, 7.5 -> 7 pixels wide.
    CHECK(aliased_point_width(1.0f) == 1);
    CHECK(aliased_point_width(1.4f) == 1);
    CHECK(aliased_point_width(1.5f) == 1);
    CHECK(aliased_point_width(1.6f) == 2);
    CHECK(aliased_point_width(2.5f) == 2);
    CHECK(aliased_point_width(2.6f) == 3);
    CHECK(aliased_point_width(7.5f) == 7);
    CHECK(aliased_point_width(8.0f) == 8);
    CHECK(aliased_point_width(255.0f) == 255);   // GL_ALIASED_POINT_SIZE_RANGE is [1, 255] in Mesa
    // Size-1 point centred exactly on the pixel corner (10, 20): Mesa lights (10, 19).
    const PixelRect r = aliased_point_rect(10.0f, 20.0f, 1.0f);
    CHECK(r.x0 == 10);
    CHECK(r.y0 == 19);
    CHECK(r.x1 == 11);
    CHECK(r.y1 == 20);
}
