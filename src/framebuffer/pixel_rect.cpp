#include "framebuffer/pixel_rect.hpp"

#include <algorithm>
#include <cmath>

#include "fragment/tests.hpp"

namespace fixpipe {

namespace {

// The window pixels [lo, hi) covered by the rectangle along one axis and, for each, its source
// index: index(p) = floor((p + 0.5 - origin) / zoom).
struct AxisMap {
    int lo = 0, hi = 0;
    float origin = 0, zoom = 1;
    int count = 0;
    int index(int p) const {
        const float f = (static_cast<float>(p) + 0.5f - origin) / zoom;
        if (!(std::fabs(f) < 1073741824.0f)) return -1;  // far outside the image (or NaN): no pixel
        return static_cast<int>(std::floor(f));
    }
};

AxisMap axis(int origin, float zoom, int count) {
    AxisMap a;
    a.origin = static_cast<float>(origin);
    a.zoom = zoom;
    a.count = count;
    const float e0 = a.origin, e1 = a.origin + zoom * static_cast<float>(count);
    const float lo = std::min(e0, e1), hi = std::max(e0, e1);
    // Pixel p is inside when lo <= p + 0.5 < hi. Clamped before the conversion: a huge zoom gives
    // +-inf (or NaN) here, which does not fit an int (found by the gl_stream fuzzer,
    // tests/fuzz/regressions/gl_stream/pixel_zoom_inf, pixel_zoom_huge_rows); nothing is drawn that far out.
    const auto edge = [](float v) {
        static constexpr float kFar = 1073741824.0f;  // 2^30 pixels
        return std::isnan(v) ? 0 : static_cast<int>(std::ceil(std::clamp(v - 0.5f, -kFar, kFar)));
    };
    a.lo = edge(lo);
    a.hi = edge(hi);
    return a;
}

}  // namespace

void draw_pixel_rectangle(const PixelRectTarget& t, int x, int y, float zoom_x, float zoom_y, const PixelRectImage& img) {
    if (img.width <= 0 || img.height <= 0 || zoom_x == 0.0f || zoom_y == 0.0f) return;
    const AxisMap ax = axis(x, zoom_x, img.width), ay = axis(y, zoom_y, img.height);
    const int H = t.framebuffer_height;
    const int x0 = std::max(ax.lo, t.clip.x0), x1 = std::min(ax.hi, t.clip.x1);
    if (x0 >= x1) return;
    const raster::AttributePlane z_plane{0.0f, 0.0f, t.z}, w_plane{0.0f, 0.0f, 1.0f};
    FragmentSpan span;
    span.w_plane = w_plane;
    // Only the rows inside the clip rectangle are visited (a huge zoom spans up to 2^31 rows).
    const int y_lo = std::max(ay.lo, H - t.clip.y1), y_hi = std::min(ay.hi, H - t.clip.y0);
    for (int yw = y_lo; yw < y_hi; ++yw) {
        const int row = H - 1 - yw;
        if (row < t.clip.y0 || row >= t.clip.y1) continue;
        const int j = ay.index(yw);
        if (j < 0 || j >= img.height) continue;
        for (int xs = x0; xs < x1; xs += FragmentSpan::kMaxLength) {
            const int n = std::min(FragmentSpan::kMaxLength, x1 - xs);
            span.begin(xs, row, n);
            interpolate_span(span, z_plane, w_plane, *t.varyings, nullptr, t.constant);
            for (int k = 0; k < n; ++k) {
                const int i = ax.index(xs + k);
                if (i < 0 || i >= img.width) {
                    span.mask &= ~(std::uint64_t{1} << k);
                    continue;
                }
                const std::size_t src = static_cast<std::size_t>(j) * img.width + i;
                if (img.coverage && !img.coverage[src]) span.mask &= ~(std::uint64_t{1} << k);
                if (img.rgba)
                    for (int c = 0; c < 4; ++c) span.varying[kVaryingColor + c][k] = img.rgba[src * 4 + c];
                if (img.depth) span.z[k] = img.depth[src];
            }
            if (span.mask) process_fragments(*t.fragment, span);
        }
    }
}

void draw_stencil_rectangle(DepthBuffer& db, const raster::PixelRect& clip, int framebuffer_height, int x, int y,
                            float zoom_x, float zoom_y, int width, int height, const std::uint8_t* values,
                            std::uint8_t write_mask) {
    if (db.stencil_bits() == 0 || width <= 0 || height <= 0 || zoom_x == 0.0f || zoom_y == 0.0f) return;
    const AxisMap ax = axis(x, zoom_x, width), ay = axis(y, zoom_y, height);
    const int y_lo = std::max(ay.lo, framebuffer_height - clip.y1), y_hi = std::min(ay.hi, framebuffer_height - clip.y0);
    for (int yw = y_lo; yw < y_hi; ++yw) {
        const int row = framebuffer_height - 1 - yw;
        if (row < clip.y0 || row >= clip.y1) continue;
        const int j = ay.index(yw);
        if (j < 0 || j >= height) continue;
        for (int xw = std::max(ax.lo, clip.x0); xw < std::min(ax.hi, clip.x1); ++xw) {
            const int i = ax.index(xw);
            if (i < 0 || i >= width) continue;
            const std::uint8_t s = stencil_get(db, xw, row);
            const std::uint8_t v = values[static_cast<std::size_t>(j) * width + i];
            stencil_set(db, xw, row, static_cast<std::uint8_t>((s & ~write_mask) | (v & write_mask)));
        }
    }
}

}  // namespace fixpipe
