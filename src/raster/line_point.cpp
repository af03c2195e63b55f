#include "raster/line_point.hpp"

#include <algorithm>

#include "raster/line_rules.hpp"
#include "raster/point_rules.hpp"

namespace fixpipe::raster {

namespace {

std::uint64_t low_bits(int n) { return n >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1); }

}  // namespace

void rasterize_line(const PipelineVertex& a, const PipelineVertex& b, const PixelRect& clip, const LineOptions& opt,
                    const FragmentSink& sink) {
    AliasedLineSetup setup;
    if (!setup_aliased_line(a.window[0], a.window[1], b.window[0], b.window[1], opt.width, setup)) return;
    const AttributePlane z_plane = line_attribute_plane(setup, a.window[2], b.window[2]);
    const AttributePlane w_plane = line_attribute_plane(setup, a.window[3], b.window[3]);
    AttributePlane planes[kMaxVaryings];
    const int nv = opt.varying_count;
    if (!opt.flat_varyings)
        for (int k = 0; k < nv; ++k)
            planes[k] = line_attribute_plane(setup, a.varying[k] * a.window[3], b.varying[k] * b.window[3]);

    FragmentSpan span;
    for_each_line_span(setup, clip, [&](int py, int xbegin, int xend) {
        const float fy = static_cast<float>(py);
        for (int x = xbegin; x < xend; x += FragmentSpan::kMaxLength) {
            const int n = std::min(FragmentSpan::kMaxLength, xend - x);
            span.x = x;
            span.row = py;
            span.length = n;
            span.mask = low_bits(n);
            float oow[FragmentSpan::kMaxLength];
            for (int i = 0; i < n; ++i) {
                const float fx = static_cast<float>(x + i);
                span.z[i] = z_plane.at(fx, fy);
                oow[i] = w_plane.at(fx, fy);
            }
            for (int k = 0; k < nv; ++k) {
                if (opt.flat_varyings) std::fill_n(span.varying[k], n, opt.flat_varyings[k]);
                else
                    for (int i = 0; i < n; ++i) span.varying[k][i] = planes[k].at(static_cast<float>(x + i), fy) / oow[i];
            }
            sink(span);
        }
    });
}

void rasterize_point(const PipelineVertex& v, const PixelRect& clip, const PointOptions& opt, const FragmentSink& sink) {
    const PixelRect r = aliased_point_rect(v.window[0], v.window[1], opt.size);
    const int x0 = std::max(r.x0, clip.x0), x1 = std::min(r.x1, clip.x1);
    const int y0 = std::max(r.y0, clip.y0), y1 = std::min(r.y1, clip.y1);
    FragmentSpan span;
    for (int py = y0; py < y1; ++py) {
        for (int x = x0; x < x1; x += FragmentSpan::kMaxLength) {
            const int n = std::min(FragmentSpan::kMaxLength, x1 - x);
            span.x = x;
            span.row = py;
            span.length = n;
            span.mask = low_bits(n);
            std::fill_n(span.z, n, v.window[2]);
            for (int k = 0; k < opt.varying_count; ++k) std::fill_n(span.varying[k], n, v.varying[k]);
            sink(span);
        }
    }
}

}  // namespace fixpipe::raster
