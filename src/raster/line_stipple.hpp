// Line stipple (GL 1.5 section 3.4.2), as Mesa's draw module applies it before llvmpipe
// rasterizes lines: the line from a to b (window coordinates) is walked one step per pixel of its
// major-axis length; the stipple bit of step i is bit ((counter / factor) & 15) of the pattern,
// counter counting steps since the last reset. Every maximal run of "on" steps [i0, i1) becomes its
// own line segment from P(i0 / length) to P(i1 / length), with every vertex value (window position,
// 1/w, varyings, back colours) interpolated linearly in window space, and is rasterized with the
// ordinary aliased-line rules (first pixel drawn, last not).
#pragma once

#include <cmath>

#include "primitive/primitive_ops.hpp"
#include "raster/raster_common.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe::raster {

inline bool line_stipple_bit(const LineStippleConfig& s, int counter) {
    const int b = (counter / s.factor) & 15;
    return ((s.pattern >> b) & 1u) != 0;
}

inline PipelineVertex window_lerp(const PipelineVertex& a, const PipelineVertex& b, float t) {
    PipelineVertex v = a;
    for (int i = 0; i < 4; ++i) v.window[i] = a.window[i] + t * (b.window[i] - a.window[i]);
    for (int k = 0; k < kMaxVaryings; ++k) v.varying[k] = a.varying[k] + t * (b.varying[k] - a.varying[k]);
    for (int k = 0; k < 8; ++k) v.back_color[k] = a.back_color[k] + t * (b.back_color[k] - a.back_color[k]);
    return v;
}

// Calls emit(p, q) for each "on" dash of the stippled line a -> b; `counter` carries the stipple
// counter across the segments of a strip.
template <class Emit>
void stipple_line(const PipelineVertex& a, const PipelineVertex& b, const LineStippleConfig& s, int& counter,
                  Emit&& emit) {
    // A line with an endpoint too far out to snap is not drawn (raster_common.hpp): walking it one
    // step per pixel would take up to 2^31 steps (gl_stream fuzzer, regression
    // stipple_line_far_endpoint). It goes on whole, for the rasterizer to drop.
    if (!drawable_position(a.window[0], a.window[1]) || !drawable_position(b.window[0], b.window[1])) {
        emit(a, b);
        return;
    }
    const float dx = b.window[0] - a.window[0], dy = b.window[1] - a.window[1];
    const float length = std::fmax(std::fabs(dx), std::fabs(dy));
    const int period = 16 * s.factor;  // the pattern repeats: the counter is kept below it
    bool on = false;
    float start = 0.0f;
    int i = 0;
    for (; static_cast<float>(i) < length; ++i) {
        const bool bit = line_stipple_bit(s, counter);
        if (bit != on) {
            if (on) {
                if (start != static_cast<float>(i))
                    emit(window_lerp(a, b, start / length), window_lerp(a, b, static_cast<float>(i) / length));
            } else {
                start = static_cast<float>(i);
            }
            on = bit;
        }
        if (++counter >= period) counter -= period;
    }
    if (on && start < length) emit(window_lerp(a, b, start / length), window_lerp(a, b, 1.0f));
}

}  // namespace fixpipe::raster
