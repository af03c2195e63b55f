// Aliased (non-smooth) line rasterization rules of Mesa 22.3 llvmpipe, found by experiment against
// the installed libOSMesa (see docs: "Lines and points"). Coordinates are window coordinates as the
// rasterizer setup sees them: x to the right, y DOWN (row 0 = top row of the framebuffer), pixel
// (px, py) has its centre at (px + 0.5, py + 0.5).
//
// Summary of the model (details in line_rules.cpp):
//  - The line is a parallelogram: for an x-major line (|dx| >= |dy|) it has two vertical sides at
//    the (possibly shifted) endpoints and is round(width) pixels tall; a y-major line is the same
//    with x and y exchanged. The shifts implement a diamond-exit rule for the first and last pixel.
//  - Corners are snapped to 1/256 pixel; coverage uses the same edge functions and fill convention
//    as triangles (left and bottom edges (y down) inclusive, top and right edges exclusive).
//  - Attributes vary along the major axis only (dady = 0 for x-major lines, dadx = 0 for y-major).
#pragma once

#include <cstdint>

#include "raster/raster_common.hpp"

namespace fixpipe::raster {

// PixelRect and AttributePlane come from raster_common.hpp (shared with the triangle rasterizer).

struct AliasedLineSetup {
    // Four edge functions of the snapped parallelogram (8 subpixel bits). Pixel (px, py) is covered
    // iff c[i] + 256*(dcdy[i]*py - dcdx[i]*px) > 0 for all four edges, and it lies inside bbox.
    std::int64_t c[4];
    std::int64_t dcdx[4];
    std::int64_t dcdy[4];
    PixelRect bbox;   // half-open pixel bounding box of the snapped corners (fill convention applied)
    // Unsnapped start point and start - end, from which the attribute planes are built.
    float xs, ys;     // start vertex (x0, y0) as passed to setup_aliased_line
    float dx, dy;     // start - end
};

// false when the line covers no pixel at all (zero length, or an empty footprint after the
// endpoint rule).
bool setup_aliased_line(float x0, float y0, float x1, float y1, float width, AliasedLineSetup& out);

// Covered pixels inside clip, one call per non-empty row in increasing py: fn(py, xbegin, xend),
// [xbegin, xend) the covered run.
namespace detail {
// floor(n / d) for d > 0
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d)
{
    const std::int64_t q = n / d;
    return (q * d != n && n < 0) ? q - 1 : q;
}
}  // namespace detail

template <class RowFn>
void for_each_line_span(const AliasedLineSetup& s, const PixelRect& clip, RowFn&& fn)
{
    const int ybeg = s.bbox.y0 > clip.y0 ? s.bbox.y0 : clip.y0;
    const int yend = s.bbox.y1 < clip.y1 ? s.bbox.y1 : clip.y1;
    const int xlo = s.bbox.x0 > clip.x0 ? s.bbox.x0 : clip.x0;
    const int xhi = s.bbox.x1 < clip.x1 ? s.bbox.x1 : clip.x1;
    if (xlo >= xhi) return;
    for (int py = ybeg; py < yend; ++py) {
        std::int64_t xb = xlo, xe = xhi;
        bool empty = false;
        for (int i = 0; i < 4 && !empty; ++i) {
            // covered iff k - D*px > 0 with k = c + 256*dcdy*py, D = 256*dcdx
            const std::int64_t k = s.c[i] + 256 * s.dcdy[i] * py;
            const std::int64_t d = 256 * s.dcdx[i];
            if (d == 0) {
                if (k <= 0) empty = true;
            } else if (d > 0) {
                // k - d*px > 0  <=>  px < k/d  <=>  px < ceil(k/d)
                const std::int64_t q = -detail::floor_div(-k, d);
                if (q < xe) xe = q;
            } else {
                // k + |d|*px > 0  <=>  px > -k/|d|  <=>  px >= floor(-k/|d|) + 1
                const std::int64_t q = detail::floor_div(-k, -d) + 1;
                if (q > xb) xb = q;
            }
            if (xb >= xe) empty = true;
        }
        if (!empty) fn(py, static_cast<int>(xb), static_cast<int>(xe));
    }
}

// The plane llvmpipe evaluates for an attribute that is a_start at (x0,y0) and a_end at (x1,y1),
// bit for bit (colour, z, 1/w, colour*(1/w), ...). Perspective-correct attributes: pass a*(1/w)
// at both ends, build the 1/w plane the same way, and per pixel compute a_plane * (1.0f / w_plane)
// (reciprocal, then multiply: a plain a_plane / w_plane differs in the last bit about 1 time in 4).
// z is screen-linear: pass z_w of the two ends.
AttributePlane line_attribute_plane(const AliasedLineSetup& s, float a_start, float a_end);

}  // namespace fixpipe::raster
