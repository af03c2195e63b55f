#include "vertex/transform.hpp"

#include <cmath>

namespace fixpipe {

void transform_position(const Matrix& mvp, const float obj[4], float clip[4]) {
    const auto& m = mvp.m;
    for (int r = 0; r < 4; ++r)
        clip[r] = ((obj[0] * m[r] + obj[1] * m[4 + r]) + obj[2] * m[8 + r]) + obj[3] * m[12 + r];
}

std::uint8_t compute_clip_mask(const float c[4]) {
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]) || !std::isfinite(c[3]))
        return kClipInvalid;
    const float w = c[3];
    if (w == 0.0f) return kClipInvalid;  // only (0,0,0,0) is "inside" with w = 0: no position
    std::uint8_t mask = 0;
    if (w - c[0] < 0.0f) mask |= kClipRight;
    if (w + c[0] < 0.0f) mask |= kClipLeft;
    if (w - c[1] < 0.0f) mask |= kClipTop;
    if (w + c[1] < 0.0f) mask |= kClipBottom;
    if (w + c[2] < 0.0f) mask |= kClipNear;
    if (w - c[2] < 0.0f) mask |= kClipFar;
    return mask;
}

static float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

void run_vertex_stage(const VertexStageState& state, const VertexBatch& in, std::vector<PipelineVertex>& out) {
    out.resize(in.size());
    run_vertex_stage_range(state, in, out.data(), 0, in.size());
}

namespace {

// One vertex through the stage: it depends on nothing but itself and the batch's state.
void process_vertex(const VertexStageState& state, const SubmittedVertex& s, PipelineVertex& v) {
    // Position: object -> clip coordinates (GL 1.5 section 2.11), and eye coordinates for the
    // stages that work in eye space.
    transform_position(state.modelview_projection, s.position.data(), v.clip);
    v.clip_mask = compute_clip_mask(v.clip);
    transform_position(state.modelview, s.position.data(), v.eye);
    v.edge_flag = s.edge_flag;

    // Colour (section 2.14): unlit, the current colour clamped to [0, 1].
    for (int c = 0; c < 4; ++c) v.varying[kVaryingColor + c] = clamp01(s.color[c]);
    for (int c = 0; c < 4; ++c) v.varying[kVaryingSecondary + c] = clamp01(s.secondary_color[c]);
    for (int c = 0; c < 8; ++c) v.back_color[c] = v.varying[c];
    // Lit (section 2.14.1, vertex/lighting.cpp): primary and secondary colour of both faces.
    if (state.lighting) {
        LitColors lit;
        shade_vertex(*state.lighting, v.eye, s.normal.data(), s.color.data(), s.material, lit);
        const bool two = state.lighting->two_side;
        for (int c = 0; c < 4; ++c) {
            v.varying[kVaryingColor + c] = lit.front_primary[c];
            v.varying[kVaryingSecondary + c] = lit.front_secondary[c];
            v.back_color[c] = two ? lit.back_primary[c] : lit.front_primary[c];
            v.back_color[4 + c] = two ? lit.back_secondary[c] : lit.front_secondary[c];
        }
    }

    // Texture coordinates (section 2.11.4-2.11.5): unit u's current coordinates.
    for (int u = 0; u < limits::kTextureUnits; ++u)
        for (int c = 0; c < 4; ++c) v.varying[kVaryingTexcoord + 4 * u + c] = s.texcoord[u][c];
    // Units that texture this batch: texgen, then the unit's texture matrix (vertex/texgen.cpp).
    if (state.texcoords) compute_texcoords(*state.texcoords, s, v.eye, v);

    // Fog coordinate (section 3.10): glFogCoord's value, or the eye-space distance
    // approximation |z_eye|.
    v.varying[kVaryingFog] = state.fog_from_coordinate ? s.fog_coord : std::fabs(v.eye[2]);
}

}  // namespace

void run_vertex_stage_range(const VertexStageState& state, const VertexBatch& in, PipelineVertex* out,
                            std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) process_vertex(state, in[i], out[i]);
}

void run_vertex_stage_list(const VertexStageState& state, const VertexBatch& in, PipelineVertex* out,
                           const std::uint32_t* positions, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) process_vertex(state, in[positions[k]], out[positions[k]]);
}

}  // namespace fixpipe
