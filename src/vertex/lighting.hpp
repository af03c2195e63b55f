// Fixed-function lighting, per vertex (GL 1.5 section 2.14.1), with Mesa llvmpipe's float
// arithmetic (rules section 6).
//
// prepare_lighting() runs once per batch: it decodes the lighting state into LightingSetup (the
// normal matrix, enabled lights with their eye-space data, half vectors for directional lights and
// an infinite viewer, spot cosines, colour-material tracking). shade_vertex() then lights one vertex.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "state/lighting_state.hpp"
#include "state/matrix.hpp"

namespace fixpipe {

struct PreparedLight {
    int number = 0;                    // i of GL_LIGHTi
    Vec4 ambient, diffuse, specular;   // the light's colours
    bool positional = false;           // w != 0
    std::array<float, 3> position{};   // positional: P / w in eye coordinates
    std::array<float, 3> direction{};  // directional: normalize(P.xyz)
    std::array<float, 3> half_infinite{};  // directional + infinite viewer: normalize(direction + (0,0,1))
    bool spot = false;                 // cutoff != 180
    std::array<float, 3> spot_direction{};  // normalized
    float cos_cutoff = -1.0f;
    float spot_exponent = 0.0f;
    bool attenuated = false;           // (k0, k1, k2) != (1, 0, 0)
    float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
};

struct LightingSetup {
    bool enabled = false;
    bool two_side = false;
    bool local_viewer = false;
    bool separate_specular = false;
    bool normalize = false;
    bool rescale = false;
    float rescale_factor = 1.0f;
    // n_eye[i] = (n[0]*normal_matrix[0][i] + n[1]*normal_matrix[1][i]) + n[2]*normal_matrix[2][i]: the
    // rows of the inverse modelview's upper 3x3 (the inverse transpose applied to the normal).
    float normal_matrix[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int light_count = 0;
    std::array<PreparedLight, limits::kMaxLights> lights;
    Vec4 model_ambient{};
    MaterialPair material;                                   // the material for vertices without their own
    const std::vector<MaterialPair>* vertex_materials = nullptr;  // per-vertex materials, or null
    // Mesa's shortcut for a zero shininess: the specular factor is then (n.L > 0) alone, instead of
    // (n.L > 0) * max(n.h, 0)^0 (which is 0 for n.h <= 0, pow(0, y) being 0). It takes it only when
    // the front shininess is 0 and, with two-sided lighting, the back one too.
    bool zero_shininess = false;
    // Colour material: the vertex colour replaces these terms of these faces.
    std::uint8_t color_material_front = 0, color_material_back = 0;  // MaterialBits
};

// Build the per-batch setup. `modelview` is the current modelview matrix; `color_material` the
// GL_COLOR_MATERIAL enable; `normalize`/`rescale` the GL_NORMALIZE / GL_RESCALE_NORMAL enables.
void prepare_lighting(const LightingState& state, const Matrix& modelview, bool normalize, bool rescale,
                      bool color_material, LightingSetup& out);

struct LitColors {
    float front_primary[4], front_secondary[4];
    float back_primary[4], back_secondary[4];  // only when two_side
};

// The terms of the front-face lighting equation for one vertex, for the tracer (src/trace):
//   colour = emission + ambient_material * ambient_model
//          + sum over lights of att * spot * (ambient + max(n.L, 0) diffuse + f (n.h)^s specular)
struct LightContribution {
    int number = 0;  // GL_LIGHT<number>
    float n_dot_l = 0, n_dot_h = 0, attenuation = 1, spot = 1;
    float ambient[3] = {0, 0, 0}, diffuse[3] = {0, 0, 0}, specular[3] = {0, 0, 0};  // after att * spot
};
struct LightingExplanation {
    float normal[3] = {0, 0, 0};  // the normal the equation used (transformed, rescaled/normalized)
    float emission[3] = {0, 0, 0}, scene_ambient[3] = {0, 0, 0};
    float shininess = 0;
    int light_count = 0;
    LightContribution light[limits::kMaxLights];
};

// Light one vertex: eye-space position, object-space normal, the vertex's current colour, and the
// index of its per-vertex material (ignored without per-vertex materials). Colours are clamped to
// [0, 1]; without separate specular the secondary colours are zero.
void shade_vertex(const LightingSetup& setup, const float eye[4], const float normal[3], const float color[4],
                  std::uint32_t material_index, LitColors& out, LightingExplanation* why = nullptr);

// The eye-space normal the lighting equation uses (transformed, rescaled, normalized), exposed for
// tests.
void transform_normal(const LightingSetup& setup, const float normal[3], float out[3]);

// x^y as llvmpipe evaluates it for lighting: 0 when x is 0, else x^y.
float lighting_pow(float x, float y);

}  // namespace fixpipe
