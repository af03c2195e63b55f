// Aliased line setup matching Mesa 22.3 llvmpipe. Everything here was found by experiment against
// the installed libOSMesa (0 coverage and 0 colour mismatches on 80,000+ random lines of widths
// 0.5..10, all octants, exact diagonals, endpoints on centres, edges, corners and snapping ties,
// plus clipped lines, strips, loops and polygon-mode edges; attribute planes bit-exact on float
// render targets); the code is our own.
//
// The rule, for an x-major line (|dx| >= |dy| with dx = x0 - x1, dy = y0 - y1, start minus end;
// a y-major line is the same with the roles of x and y exchanged and its own sign tests below):
//  1. Zero length (dx*dx + dy*dy == 0 in float): nothing is drawn.
//  2. Thickness: round(max(width, 1)) pixels, halves away from zero (1.5 -> 2, 2.5 -> 3).
//  3. Endpoint rule ("diamond exit"): for each endpoint, its offset from its pixel centre
//     (fx, fy) = (x - floor(x) - 0.5, y - floor(y) - 0.5) decides whether the pixel containing it
//     should be drawn (start: drawn when inside the pixel's diamond |fx| + |fy| < 0.5, or when the
//     line leaves the diamond; end: not drawn when inside the diamond, ...). When the plain
//     parallelogram from endpoint to endpoint would decide that pixel's column differently, that
//     end of the parallelogram is moved along the line to the pixel's column edge.
//  4. The parallelogram has vertical sides at the (moved) endpoints and is `thickness` tall,
//     centred on the line; its corners are snapped to 1/256 pixel after subtracting the pixel-centre
//     offset 0.5, rounding halves away from zero.
//  5. Coverage is the triangle edge-function test on those corners: left edges and bottom edges
//     (y down) inclusive, top and right edges exclusive.
#include "raster/line_rules.hpp"

#include <cmath>

namespace fixpipe::raster {

namespace {

constexpr int kSubpixel = 256;   // 8 subpixel bits

// Line corners are snapped to 1/256 with rounding half away from zero, computed as a float add of
// 0.5 followed by truncation (so the add itself rounds in float).
int snap(float v)
{
    const float s = v * static_cast<float>(kSubpixel);
    return s >= 0.0f ? static_cast<int>(s + 0.5f) : static_cast<int>(s - 0.5f);
}

// +1 for zero and positive values, -1 for negative ones.
int sgn(float v) { return v >= 0.0f ? 1 : -1; }

float frac(float v) { return v - std::floor(v); }

// Offset of a coordinate from the centre of its pixel, in [-0.5, 0.5).
float centre_offset(float v) { return v - std::floor(v) - 0.5f; }

}  // namespace

bool setup_aliased_line(float x0, float y0, float x1, float y1, float width, AliasedLineSetup& out)
{
    const float dx = x0 - x1;   // start minus end
    const float dy = y0 - y1;
    const float len2 = dx * dx + dy * dy;
    out.xs = x0;
    out.ys = y0;
    out.dx = dx;
    out.dy = dy;
    out.bbox = {0, 0, 0, 0};
    if (len2 == 0.0f) return false;
    // A segment whose endpoints came back NaN or huge from clipping is not drawn (raster_common.hpp),
    // rather than snapped to the 24.8 fixed-point corners (where it would overflow int).
    if (!drawable_position(x0, y0) || !drawable_position(x1, y1)) return false;

    const float w = width < 1.0f ? 1.0f : width;
    const int fixed_width = kSubpixel * static_cast<int>(std::round(w));
    const int half = fixed_width / 2;

    const float ax = centre_offset(x0), ay = centre_offset(y0);   // start
    float bx = centre_offset(x1), by = centre_offset(y1);         // end

    // The parallelogram runs from P to Q along the major axis (P, Q chosen so that the corner order
    // below is counter-clockwise on screen), with endpoint shifts (ox, oy) and (oxe, oye).
    float px, py, qx, qy;
    float ox = 0.0f, oy = 0.0f, oxe = 0.0f, oye = 0.0f;
    int X[4], Y[4];

    if (std::fabs(dx) >= std::fabs(dy)) {
        // x-major
        const float slope = dy / dx;
        // An end exactly on a row boundary of a line going down (y down: dy < 0) counts as being
        // at the bottom of the pixel above.
        if (by == -0.5f && dy < 0.0f) by = 0.5f;

        // Does the diamond-exit rule want the pixels containing the start / end point?
        bool draw_start;
        if (std::fabs(ax) + std::fabs(ay) < 0.5f) draw_start = true;
        else if (sgn(ax) == sgn(-dx)) draw_start = false;
        else if (sgn(-ay) != sgn(dy)) draw_start = true;
        else {
            const float yi = frac(y0) + ax * slope;
            draw_start = yi < 1.0f && yi > 0.0f;
        }
        bool draw_end;
        if (std::fabs(bx) + std::fabs(by) < 0.5f) draw_end = false;
        else if (sgn(bx) != sgn(-dx)) draw_end = false;
        else if (sgn(-by) == sgn(dy)) draw_end = true;
        else {
            const float yi = frac(y1) + bx * slope;
            draw_end = yi < 1.0f && yi > 0.0f;
        }
        // Would the unmoved parallelogram cover the start / end pixel's column?
        const bool covers_start = sgn(-ax) != sgn(dx);
        const bool covers_end = sgn(bx) == sgn(-dx) || bx == 0.0f;
        // Where they disagree, move that end to the column edge of its pixel.

        if (dx < 0.0f) {   // going right: P = end, Q = start
            px = x1; py = y1; qx = x0; qy = y0;
            if (covers_start != draw_start) { oxe = -ax - 0.5f; oye = oxe * slope; }
            if (covers_end != draw_end) { ox = -bx - 0.5f; oy = ox * slope; }
        } else {           // going left: P = start, Q = end
            px = x0; py = y0; qx = x1; qy = y1;
            if (covers_start != draw_start) { ox = -ax + 0.5f; oy = ox * slope; }
            if (covers_end != draw_end) { oxe = -bx + 0.5f; oye = oxe * slope; }
        }
        X[0] = X[3] = snap(px + ox - 0.5f);
        X[1] = X[2] = snap(qx + oxe - 0.5f);
        const int yp = snap(py + oy - 0.5f), yq = snap(qy + oye - 0.5f);
        Y[0] = yp - half;
        Y[1] = yq - half;
        Y[2] = yq + half;
        Y[3] = yp + half;
    } else {
        // y-major
        const float slope = dx / dy;
        // The counterpart of the x-major boundary case; it never changed a pixel in our tests
        // (10,000 y-major lines ending on a column boundary), kept for symmetry.
        if (bx == -0.5f && dx < 0.0f) bx = 0.5f;

        bool draw_start;   // as for x-major, with the axes exchanged
        if (std::fabs(ax) + std::fabs(ay) < 0.5f) draw_start = true;
        else if (sgn(-ay) == sgn(dy)) draw_start = false;
        else if (sgn(ax) != sgn(-dx)) draw_start = true;
        else {
            const float xi = frac(x0) + ay * slope;
            draw_start = xi < 1.0f && xi > 0.0f;
        }
        bool draw_end;
        if (std::fabs(bx) + std::fabs(by) < 0.5f) draw_end = false;
        else if (sgn(-by) != sgn(dy)) draw_end = false;
        else if (sgn(bx) == sgn(-dx)) draw_end = true;
        else {
            const float xi = frac(x1) + by * slope;
            draw_end = xi < 1.0f && xi >= 0.0f;
        }
        const bool covers_start = sgn(ay) == sgn(dy);
        const bool covers_end = sgn(-by) == sgn(dy) || by == 0.0f;

        if (dy > 0.0f) {   // going up: P = end (top), Q = start
            px = x1; py = y1; qx = x0; qy = y0;
            if (covers_start != draw_start) { oye = -ay + 0.5f; oxe = oye * slope; }
            if (covers_end != draw_end) { oy = -by + 0.5f; ox = oy * slope; }
        } else {           // going down: P = start (top), Q = end
            px = x0; py = y0; qx = x1; qy = y1;
            if (covers_start != draw_start) { oy = -ay - 0.5f; ox = oy * slope; }
            if (covers_end != draw_end) { oye = -by - 0.5f; oxe = oye * slope; }
        }
        const int xp = snap(px + ox - 0.5f), xq = snap(qx + oxe - 0.5f);
        X[0] = xp - half;
        X[1] = xq - half;
        X[2] = xq + half;
        X[3] = xp + half;
        Y[0] = Y[3] = snap(py + oy - 0.5f);
        Y[1] = Y[2] = snap(qy + oye - 0.5f);
    }

    int minx = X[0], maxx = X[0], miny = Y[0], maxy = Y[0];
    for (int i = 1; i < 4; ++i) {
        minx = X[i] < minx ? X[i] : minx;
        maxx = X[i] > maxx ? X[i] : maxx;
        miny = Y[i] < miny ? Y[i] : miny;
        maxy = Y[i] > maxy ? Y[i] : maxy;
    }
    // Left edges inclusive, top edges (y down) exclusive: ceil for x, floor + 1 for y.
    out.bbox.x0 = (minx + kSubpixel - 1) >> 8;
    out.bbox.x1 = (maxx + kSubpixel - 1) >> 8;
    out.bbox.y0 = (miny + kSubpixel) >> 8;
    out.bbox.y1 = (maxy + kSubpixel) >> 8;

    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) & 3;
        const std::int64_t ex = static_cast<std::int64_t>(Y[i]) - Y[j];   // dcdx
        const std::int64_t ey = static_cast<std::int64_t>(X[i]) - X[j];   // dcdy
        std::int64_t c = ex * X[i] - ey * Y[i];
        if (ex < 0 || (ex == 0 && ey < 0)) c += 1;   // left and bottom edges inclusive
        out.dcdx[i] = ex;
        out.dcdy[i] = ey;
        out.c[i] = c;
    }
    return out.bbox.x0 < out.bbox.x1 && out.bbox.y0 < out.bbox.y1;
}

AttributePlane line_attribute_plane(const AliasedLineSetup& s, float a_start, float a_end)
{
    // The attribute varies along the major axis only (dady = 0 for an x-major line, dadx = 0 for a
    // y-major one), anchored at the start vertex. For an x-major line, with slope = dy/dx,
    //     dadx = ((a_start - a_end) * (dx * (1 + slope*slope))) * (1 / (dx*dx + dy*dy)),
    // which is (a_start - a_end)/dx in exact arithmetic; this exact sequence of float operations is
    // the one that reproduces Mesa bit for bit (checked on float render targets). y-major lines
    // are the same with x and y exchanged.
    const float da = a_start - a_end;
    const bool x_major = std::fabs(s.dx) >= std::fabs(s.dy);
    const float major = x_major ? s.dx : s.dy;
    const float minor = x_major ? s.dy : s.dx;
    const float slope = minor / major;
    const float ooa = 1.0f / (s.dx * s.dx + s.dy * s.dy);
    const float g = (da * (major * (1.0f + slope * slope))) * ooa;
    const float dadx = x_major ? g : 0.0f;
    const float dady = x_major ? 0.0f : g;
    const float a0 = a_start - (dadx * (s.xs - 0.5f) + dady * (s.ys - 0.5f));
    return {dadx, dady, a0};
}

}  // namespace fixpipe::raster
