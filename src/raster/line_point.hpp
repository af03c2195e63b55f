// Aliased lines and points: coverage from the llvmpipe rules in line_rules / point_rules, then
// the same fragment spans as triangles.
#pragma once

#include "fragment/fragment_ops.hpp"
#include "raster/raster_common.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe::raster {

struct LineOptions {
    const VaryingSet* varyings = nullptr;
    const PipelineVertex* flat = nullptr;  // flat shading: the provoking vertex
    float width = 1.0f;
    std::uint32_t constant_slots = 0;  // slots constant over the batch: not interpolated
};

// Window-space segment a -> b (the first pixel is drawn, the last is not, as the diamond-exit
// rule says).
// Sink: FragmentSink, or trace::TracedFragmentSink (instantiated in the .cpp file).
template <class Sink>
void rasterize_line(const PipelineVertex& a, const PipelineVertex& b, const PixelRect& clip, const LineOptions& opt,
                    const Sink& sink);

struct PointOptions {
    const VaryingSet* varyings = nullptr;
    float size = 1.0f;
    bool flat = false;  // flat shading: varyings are constant, not perspective-corrected
    std::uint32_t constant_slots = 0;
    bool smooth = false;  // GL_POINT_SMOOTH (issue 6, raster/smooth_point.hpp)
};

// Sink: FragmentSink, or trace::TracedFragmentSink (instantiated in the .cpp file).
template <class Sink>
void rasterize_point(const PipelineVertex& v, const PixelRect& clip, const PointOptions& opt, const Sink& sink);

}  // namespace fixpipe::raster
