#include "raster/line_point.hpp"

#include <algorithm>

#include "raster/line_rules.hpp"
#include "raster/point_rules.hpp"
#include "raster/smooth_point.hpp"

#include "trace/trace_recorder.hpp"

namespace fixpipe::raster {

template <class Sink>
void rasterize_line(const PipelineVertex& a, const PipelineVertex& b, const PixelRect& clip, const LineOptions& opt,
                    const Sink& sink) {
    AliasedLineSetup setup;
    if (!setup_aliased_line(a.window[0], a.window[1], b.window[0], b.window[1], opt.width, setup)) return;
    const AttributePlane z_plane = line_attribute_plane(setup, a.window[2], b.window[2]);
    const AttributePlane w_plane = line_attribute_plane(setup, a.window[3], b.window[3]);
    const VaryingSet& vs = *opt.varyings;
    // Flat shading holds only the colours constant (from the second vertex); see triangle.hpp.
    const std::uint32_t constant = opt.constant_slots | (opt.flat ? kFlatShadedSlots : 0u);
    AttributePlane planes[kMaxVaryings];
    float flat_value[kMaxVaryings];
    for (int j = 0; j < vs.count; ++j) {
        const int k = vs.slot[j];
        flat_value[k] = (opt.flat ? *opt.flat : b).varying[k];
        planes[k] = (constant >> k & 1u) ? AttributePlane{0.0f, 0.0f, flat_value[k] * w_plane.a0}
                                         : line_attribute_plane(setup, a.varying[k] * a.window[3], b.varying[k] * b.window[3]);
    }
    FragmentSpan span;
    span.planes = planes;
    span.w_plane = w_plane;
    for_each_line_span(setup, clip, [&](int py, int xbegin, int xend) {
        for (int x = xbegin; x < xend; x += FragmentSpan::kMaxLength) {
            span.begin(x, py, std::min(FragmentSpan::kMaxLength, xend - x));
            interpolate_span(span, z_plane, w_plane, vs, planes, flat_value, constant);
            sink(span);
        }
    });
}

template <class Sink>
void rasterize_point(const PipelineVertex& v, const PixelRect& clip, const PointOptions& opt, const Sink& sink) {
    if (!drawable_position(v.window[0], v.window[1])) return;  // e.g. a denormal w (raster_common.hpp)
    // GL_POINT_SMOOTH (issue 6): a hard-edged disc (raster/smooth_point.hpp).
    const PixelRect r = opt.smooth ? smooth_point_rect(v.window[0], v.window[1], opt.size)
                                   : aliased_point_rect(v.window[0], v.window[1], opt.size);
    const int x0 = std::max(r.x0, clip.x0), x1 = std::min(r.x1, clip.x1);
    const int y0 = std::max(r.y0, clip.y0), y1 = std::min(r.y1, clip.y1);
    // A point's attributes are constant planes, still perspective-premultiplied as llvmpipe sets
    // them up: each varying arrives as (c * 1/w) * (1 / (1/w)), which is not always c. z is the
    // vertex's window z exactly.
    const float oow = v.window[3];
    const AttributePlane z_plane{0.0f, 0.0f, v.window[2]};
    const AttributePlane w_plane{0.0f, 0.0f, oow};
    AttributePlane planes[kMaxVaryings];
    const VaryingSet& vs = *opt.varyings;
    for (int j = 0; j < vs.count; ++j) planes[vs.slot[j]] = AttributePlane{0.0f, 0.0f, v.varying[vs.slot[j]] * oow};
    const std::uint32_t constant = opt.constant_slots | (opt.flat ? kFlatShadedSlots : 0u);
    FragmentSpan span;
    span.w_plane = w_plane;
    span.planes = planes;
    for (int py = y0; py < y1; ++py) {
        for (int x = x0; x < x1; x += FragmentSpan::kMaxLength) {
            span.begin(x, py, std::min(FragmentSpan::kMaxLength, x1 - x));
            interpolate_span(span, z_plane, w_plane, vs, planes, v.varying, constant);
            if (opt.smooth) span.mask &= smooth_point_mask(v.window[0], v.window[1], opt.size, x, py, span.length);
            if (span.mask) sink(span);
        }
    }
}

// The untraced and the traced sink (primitive/assembly.cpp).
template void rasterize_line<FragmentSink>(const PipelineVertex&, const PipelineVertex&, const PixelRect&, const LineOptions&, const FragmentSink&);
template void rasterize_line<trace::TracedFragmentSink>(const PipelineVertex&, const PipelineVertex&, const PixelRect&, const LineOptions&, const trace::TracedFragmentSink&);
template void rasterize_point<FragmentSink>(const PipelineVertex&, const PixelRect&, const PointOptions&, const FragmentSink&);
template void rasterize_point<trace::TracedFragmentSink>(const PipelineVertex&, const PixelRect&, const PointOptions&, const trace::TracedFragmentSink&);

}  // namespace fixpipe::raster
