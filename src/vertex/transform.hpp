// Vertex stage: object coordinates to clip coordinates, the vertex colour, and clip codes.
#pragma once

#include <vector>

#include "state/matrix.hpp"
#include "vertex/lighting.hpp"
#include "vertex/pipeline_vertex.hpp"
#include "vertex/texgen.hpp"
#include "vertex/vertex_batch.hpp"

namespace fixpipe {

struct VertexStageState {
    bool fog_from_coordinate = false;  // GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE
    Matrix modelview;
    Matrix modelview_projection;  // projection * modelview, computed once per batch
    const LightingSetup* lighting = nullptr;  // GL_LIGHTING on: the batch's lighting (vertex/lighting.hpp)
    const TexCoordStage* texcoords = nullptr;  // textured units: texgen and texture matrix (vertex/texgen.hpp)
};

// clip = ((x*c0 + y*c1) + z*c2) + w*c3 with the columns c of the MVP matrix (rules section 6).
void transform_position(const Matrix& mvp, const float obj[4], float clip[4]);
std::uint8_t compute_clip_mask(const float clip[4]);

void run_vertex_stage(const VertexStageState& state, const VertexBatch& in, std::vector<PipelineVertex>& out);
// Vertices [begin, end) of `in` into out[begin, end): each vertex depends on nothing but itself
// and the batch's state, so ranges can run on different threads (api/draw_dispatch.cpp).
void run_vertex_stage_range(const VertexStageState& state, const VertexBatch& in, PipelineVertex* out,
                            std::size_t begin, std::size_t end);
// The same for the vertices at `positions` only.
void run_vertex_stage_list(const VertexStageState& state, const VertexBatch& in, PipelineVertex* out,
                           const std::uint32_t* positions, std::size_t count);

}  // namespace fixpipe
