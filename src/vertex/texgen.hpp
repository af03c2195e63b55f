// Texture coordinates per vertex (GL 1.5 sections 2.11.4 and 2.10.2): texture coordinate
// generation (OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP) and the texture
// matrix of each enabled unit, with the float operation order of Mesa's fixed-function vertex
// program.
#pragma once

#include "state/matrix.hpp"
#include "state/texture_state.hpp"
#include "vertex/pipeline_vertex.hpp"
#include "vertex/vertex_batch.hpp"

namespace fixpipe {

struct TexCoordUnitStage {
    int unit = 0;
    bool any_gen = false;
    std::array<TexGenCoord, 4> gen;
    bool matrix = false;  // apply the texture matrix (not the identity)
    Matrix texture_matrix;
};

struct TexCoordStage {
    int count = 0;
    TexCoordUnitStage units[limits::kTextureUnits];
    bool needs_normal = false;  // a sphere, normal or reflection map
    float normal_matrix[9] = {};  // row-major inverse transpose of the modelview's upper 3x3
    bool normalize = false;
};

// Builds the per-batch stage: `units` lists the units whose coordinates the batch uses.
void prepare_texcoord_stage(const std::array<TextureUnitState, limits::kTextureUnits>& units, const bool used[],
                            const Matrix* const matrices[], const Matrix& modelview,
                            bool normalize, TexCoordStage& out);

// Writes the used units' final texture coordinates of one vertex into v.varying (eye: the
// vertex's eye coordinates).
void compute_texcoords(const TexCoordStage& stage, const SubmittedVertex& s, const float eye[4], PipelineVertex& v);

}  // namespace fixpipe
