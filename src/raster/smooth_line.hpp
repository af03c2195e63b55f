// GL_LINE_SMOOTH (issue 6), modelled on llvmpipe's output (docs/fragment-operations.md): the
// fragments are the pixels whose centres lie inside the rectangle around the segment that is
// width/2 + 0.5 wide on each side and extends 0.5 beyond each end; each fragment's alpha is
// multiplied by
//   clamp(width/2 + 0.5 - |d|, 0, 1) * clamp(t + 0.5, 0, 1) * clamp(L - t + 0.5, 0, 1)
// with d the distance of the pixel centre from the line and t its position along it (L the
// length). Attributes use the aliased-line planes (major-axis variation, line_rules.hpp).
// Not bit-exact with llvmpipe (its coverage arithmetic is not reproduced), hence the scene
// tolerance for smooth lines.
#pragma once

#include "fragment/fragment_ops.hpp"
#include "raster/line_point.hpp"

namespace fixpipe::raster {

// Sink: FragmentSink, or trace::TracedFragmentSink (instantiated in the .cpp file).
template <class Sink>
void rasterize_smooth_line(const PipelineVertex& a, const PipelineVertex& b, const PixelRect& clip,
                           const LineOptions& opt, const Sink& sink);

}  // namespace fixpipe::raster
