#include "raster/smooth_line.hpp"

#include <algorithm>
#include <cmath>

#include "raster/line_rules.hpp"

#include "trace/trace_recorder.hpp"

namespace fixpipe::raster {

namespace {
float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
}  // namespace

template <class Sink>
void rasterize_smooth_line(const PipelineVertex& a, const PipelineVertex& b, const PixelRect& clip,
                           const LineOptions& opt, const Sink& sink) {
    const float x0 = a.window[0], y0 = a.window[1], x1 = b.window[0], y1 = b.window[1];
    if (!drawable_position(x0, y0) || !drawable_position(x1, y1)) return;  // raster_common.hpp
    const float dx = x1 - x0, dy = y1 - y0;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (!(len > 0.0f)) return;
    const float ux = dx / len, uy = dy / len;
    const float half = 0.5f * opt.width + 0.5f;
    // Bounding box of the rectangle.
    const float ex = std::fabs(ux) * 0.5f + std::fabs(uy) * half, ey = std::fabs(uy) * 0.5f + std::fabs(ux) * half;
    const int bx0 = std::max(clip.x0, static_cast<int>(std::floor(std::min(x0, x1) - ex)));
    const int bx1 = std::min(clip.x1, static_cast<int>(std::ceil(std::max(x0, x1) + ex)) + 1);
    const int by0 = std::max(clip.y0, static_cast<int>(std::floor(std::min(y0, y1) - ey)));
    const int by1 = std::min(clip.y1, static_cast<int>(std::ceil(std::max(y0, y1) + ey)) + 1);
    if (bx0 >= bx1 || by0 >= by1) return;

    AliasedLineSetup setup{};
    setup.xs = x0;
    setup.ys = y0;
    setup.dx = x0 - x1;
    setup.dy = y0 - y1;
    const AttributePlane z_plane = line_attribute_plane(setup, a.window[2], b.window[2]);
    const AttributePlane w_plane = line_attribute_plane(setup, a.window[3], b.window[3]);
    const VaryingSet& vs = *opt.varyings;
    AttributePlane planes[kMaxVaryings];
    float flat_value[kMaxVaryings];
    for (int j = 0; j < vs.count; ++j) {
        const int k = vs.slot[j];
        if (opt.flat) flat_value[k] = opt.flat->varying[k];
        else planes[k] = line_attribute_plane(setup, a.varying[k] * a.window[3], b.varying[k] * b.window[3]);
    }
    FragmentSpan span;
    span.planes = opt.flat ? nullptr : planes;
    span.w_plane = w_plane;
    for (int py = by0; py < by1; ++py) {
        for (int xs = bx0; xs < bx1; xs += FragmentSpan::kMaxLength) {
            const int n = std::min(FragmentSpan::kMaxLength, bx1 - xs);
            span.begin(xs, py, n);
            float coverage[FragmentSpan::kMaxLength];
            const float cy = static_cast<float>(py) + 0.5f - y0;
            for (int i = 0; i < n; ++i) {
                const float cx = static_cast<float>(xs + i) + 0.5f - x0;
                const float t = cx * ux + cy * uy;
                const float d = std::fabs(cy * ux - cx * uy);
                if (!(d < half && t > -0.5f && t < len + 0.5f)) {
                    span.mask &= ~(std::uint64_t{1} << i);
                    coverage[i] = 0.0f;
                    continue;
                }
                coverage[i] = clamp01(half - d) * clamp01(t + 0.5f) * clamp01(len - t + 0.5f);
            }
            if (!span.mask) continue;
            interpolate_span(span, z_plane, w_plane, vs, opt.flat ? nullptr : planes, flat_value);
            float* alpha = span.varying[kVaryingColor + 3];
            for (int i = 0; i < n; ++i) alpha[i] *= coverage[i];
            sink(span);
        }
    }
}

// The untraced and the traced sink (primitive/assembly.cpp).
template void rasterize_smooth_line<FragmentSink>(const PipelineVertex&, const PipelineVertex&, const PixelRect&, const LineOptions&, const FragmentSink&);
template void rasterize_smooth_line<trace::TracedFragmentSink>(const PipelineVertex&, const PipelineVertex&, const PixelRect&, const LineOptions&, const trace::TracedFragmentSink&);

}  // namespace fixpipe::raster
