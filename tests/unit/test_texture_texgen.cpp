// Texture coordinate generation and the texture matrix (vertex/texgen.cpp).
#include <doctest/doctest.h>

#include <cmath>

#include "vertex/texgen.hpp"

using namespace fixpipe;

namespace {

TexCoordStage stage_for(const TextureUnitState& unit, const Matrix& texture_matrix, const Matrix& modelview, bool normalize) {
    std::array<TextureUnitState, limits::kTextureUnits> units{};
    units[0] = unit;
    const bool used[limits::kTextureUnits] = {true, false, false, false};
    const Matrix* matrices[limits::kTextureUnits] = {&texture_matrix, &texture_matrix, &texture_matrix, &texture_matrix};
    TexCoordStage st;
    prepare_texcoord_stage(units, used, matrices, modelview, normalize, st);
    return st;
}

SubmittedVertex vertex(float x, float y, float z) {
    SubmittedVertex v{};
    v.position = {x, y, z, 1.0f};
    v.normal = {0.0f, 0.0f, 1.0f};
    for (auto& t : v.texcoord) t = {0.25f, 0.5f, 0.0f, 1.0f};
    return v;
}

}  // namespace

TEST_CASE("texgen: OBJECT_LINEAR sums from the last component, as Mesa's vertex program") {
    TextureUnitState u;
    u.gen[0].enabled = true;
    u.gen[0].mode = TexGenMode::ObjectLinear;
    u.gen[0].object_plane = {1.0e-8f, 1.0f, -1.0f, 0.0f};
    const SubmittedVertex s = vertex(1.0f, 1.0f, 1.0f);
    PipelineVertex v{};
    const float eye[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const TexCoordStage st = stage_for(u, Matrix::identity(), Matrix::identity(), false);
    compute_texcoords(st, s, eye, v);
    // 1e-8 + (1 + (-1 + 0)) = 1e-8 exactly; left to right it would be (1e-8 + 1) - 1 = 0.
    CHECK(v.varying[kVaryingTexcoord] == 1.0e-8f);
    // T was not generated: the current coordinate passes through.
    CHECK(v.varying[kVaryingTexcoord + 1] == 0.5f);
}

TEST_CASE("texgen: EYE_LINEAR uses eye coordinates; the texture matrix applies afterwards") {
    TextureUnitState u;
    u.gen[1].enabled = true;
    u.gen[1].mode = TexGenMode::EyeLinear;
    u.gen[1].eye_plane = {0.0f, 0.0f, 2.0f, 1.0f};
    Matrix tm = Matrix::identity();
    translate(tm, 0.5f, 0.25f, 0.0f);
    const TexCoordStage st = stage_for(u, tm, Matrix::identity(), false);
    PipelineVertex v{};
    const float eye[4] = {3.0f, 4.0f, -1.5f, 1.0f};
    compute_texcoords(st, vertex(0, 0, 0), eye, v);
    CHECK(v.varying[kVaryingTexcoord + 0] == 0.75f);        // 0.25 + 0.5
    CHECK(v.varying[kVaryingTexcoord + 1] == -2.0f + 0.25f);  // 2 * -1.5 + 1, then + 0.25
    CHECK(v.varying[kVaryingTexcoord + 3] == 1.0f);
}

TEST_CASE("texgen: SPHERE_MAP, NORMAL_MAP and REFLECTION_MAP") {
    TextureUnitState u;
    for (int c = 0; c < 3; ++c) u.gen[c].enabled = true;
    u.gen[0].mode = u.gen[1].mode = TexGenMode::SphereMap;
    u.gen[2].mode = TexGenMode::NormalMap;
    const TexCoordStage st = stage_for(u, Matrix::identity(), Matrix::identity(), true);
    PipelineVertex v{};
    // Viewer straight down -z onto a surface facing the viewer: r = u - 2 n (n.u) = (0, 0, 1), m = 2 * 2.
    const float eye[4] = {0.0f, 0.0f, -5.0f, 1.0f};
    compute_texcoords(st, vertex(0, 0, -5), eye, v);
    CHECK(v.varying[kVaryingTexcoord + 0] == 0.5f);
    CHECK(v.varying[kVaryingTexcoord + 1] == 0.5f);
    CHECK(v.varying[kVaryingTexcoord + 2] == 1.0f);  // normal map: n_z
    u.gen[0].mode = u.gen[1].mode = u.gen[2].mode = TexGenMode::ReflectionMap;
    const TexCoordStage st2 = stage_for(u, Matrix::identity(), Matrix::identity(), true);
    compute_texcoords(st2, vertex(0, 0, -5), eye, v);
    CHECK(v.varying[kVaryingTexcoord + 0] == 0.0f);
    CHECK(v.varying[kVaryingTexcoord + 2] == 1.0f);
}
