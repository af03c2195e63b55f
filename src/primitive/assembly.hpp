// Primitive assembly: a batch of processed vertices and a GL primitive mode become points, line
// segments and triangles, each with its provoking vertex (rules section 2), and go on through
// clipping, culling and rasterization.
#pragma once

#include <cstdint>
#include <vector>

#include "fragment/fragment_ops.hpp"
#include "primitive/primitive_ops.hpp"
#include "primitive/select_feedback.hpp"
#include "primitive/viewport.hpp"
#include "raster/raster_common.hpp"
#include "raster/scene.hpp"
#include "raster/triangle.hpp"
#include "state/gl_types.hpp"
#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

namespace trace { class TraceRecorder; }

// Everything the primitive and raster stages need, decoded once per batch.
struct PrimitiveState {
    ViewportTransform viewport;
    raster::PixelRect clip_rect;
    VaryingSet varyings;  // the slots the batch's state needs interpolated
    std::uint32_t constant_slots = 0;  // slots whose value is the same for the whole batch
    // GL_SELECT / GL_FEEDBACK render modes: primitives are reported here instead of rasterized.
    SelectFeedbackState* select_feedback = nullptr;
    bool flat_shading = false;
    bool two_sided = false;  // two-sided lighting: back faces use PipelineVertex::back_color
    bool front_face_ccw = true;
    raster::CullMode cull = raster::CullMode::None;
    PolygonMode front_mode = PolygonMode::Fill, back_mode = PolygonMode::Fill;
    float point_size = 1.0f, line_width = 1.0f;
    // Non-indexed glBegin/glDrawArrays draws of quads take the (0,1,2),(0,2,3) diagonal when the
    // batch goes straight to the rasterizer; indexed draws and batches that need the clipper take
    // (0,1,3),(1,2,3) (rules section 2).
    bool indexed = false;
    FragmentState fragment;
    PrimitiveOpsConfig frag_ops;  // issue 6: polygon offset, user clip planes, line/polygon stipple
    // Tracing (src/trace): the recorder of a traced batch, else null; and the framebuffer it reads.
    trace::TraceRecorder* trace = nullptr;
    const Framebuffer* framebuffer = nullptr;
    // The deferred frame the batch's primitives are binned into (raster/scene.hpp); null: they
    // are rasterized at once (traced batches).
    raster::Scene* scene = nullptr;
    // Whole-draw vertex arrays: the primitives' vertices are vertices[elements[i]] for i in
    // [0, element_count) (each array element processed once); null: vertices[i] in order.
    const std::uint32_t* elements = nullptr;
    int element_count = 0;
};

// Send vertices [0, count) of `vertices` (already through the vertex stage, window coordinates
// not yet computed) down the pipeline as primitives of `mode`.
void assemble_and_draw(const PrimitiveState& state, PrimitiveMode mode, std::vector<PipelineVertex>& vertices);

}  // namespace fixpipe
