#include "vertex/texgen.hpp"

#include <cmath>

namespace fixpipe {

namespace {

// Dot products as Mesa's vertex program evaluates them: summed from the last component.
float dot4(const float a[4], const float b[4]) { return a[0] * b[0] + (a[1] * b[1] + (a[2] * b[2] + a[3] * b[3])); }
float dot3(const float a[3], const float b[3]) { return a[0] * b[0] + (a[1] * b[1] + a[2] * b[2]); }

void normalize3(float v[3]) {
    const float d = dot3(v, v);
    const float r = 1.0f / std::sqrt(d);
    for (int i = 0; i < 3; ++i) v[i] = v[i] * r;
}

}  // namespace

void prepare_texcoord_stage(const std::array<TextureUnitState, limits::kTextureUnits>& units, const bool used[],
                            const Matrix* const matrices[], const Matrix& modelview, bool normalize,
                            TexCoordStage& out) {
    out.count = 0;
    out.needs_normal = false;
    out.normalize = normalize;
    for (int u = 0; u < limits::kTextureUnits; ++u) {
        if (!used[u]) continue;
        TexCoordUnitStage& t = out.units[out.count++];
        t.unit = u;
        t.gen = units[u].gen;
        t.any_gen = false;
        for (const TexGenCoord& g : t.gen) {
            if (!g.enabled) continue;
            t.any_gen = true;
            if (g.mode == TexGenMode::SphereMap || g.mode == TexGenMode::NormalMap || g.mode == TexGenMode::ReflectionMap)
                out.needs_normal = true;
        }
        t.texture_matrix = *matrices[u];
        t.matrix = !(t.texture_matrix == Matrix::identity());
    }
    if (out.needs_normal) {
        Matrix inv;
        if (!invert(modelview, inv)) inv = Matrix::identity();
        // Row r of the inverse transpose is column r of the inverse.
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) out.normal_matrix[r * 3 + c] = inv.m[r * 4 + c];
    }
}

void compute_texcoords(const TexCoordStage& stage, const SubmittedVertex& s, const float eye[4], PipelineVertex& v) {
    float normal[3] = {0, 0, 0}, eye_hat[3] = {0, 0, 0}, refl[3] = {0, 0, 0}, sphere[2] = {0, 0};
    if (stage.needs_normal) {
        for (int r = 0; r < 3; ++r) normal[r] = dot3(&stage.normal_matrix[r * 3], s.normal.data());
        if (stage.normalize) normalize3(normal);
        for (int i = 0; i < 3; ++i) eye_hat[i] = eye[i];
        normalize3(eye_hat);
        // r = u - 2 n (n . u)
        float d = dot3(normal, eye_hat);
        d = d + d;
        for (int i = 0; i < 3; ++i) refl[i] = -d * normal[i] + eye_hat[i];
        // m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); s, t = r / m + 1/2
        const float tmp[3] = {refl[0], refl[1], refl[2] + 1.0f};
        float k = 1.0f / std::sqrt(dot3(tmp, tmp));
        k = k * 0.5f;
        sphere[0] = refl[0] * k + 0.5f;
        sphere[1] = refl[1] * k + 0.5f;
    }
    for (int k = 0; k < stage.count; ++k) {
        const TexCoordUnitStage& t = stage.units[k];
        float tc[4] = {s.texcoord[t.unit][0], s.texcoord[t.unit][1], s.texcoord[t.unit][2], s.texcoord[t.unit][3]};
        if (t.any_gen) {
            for (int c = 0; c < 4; ++c) {
                const TexGenCoord& g = t.gen[c];
                if (!g.enabled) continue;
                switch (g.mode) {
                    case TexGenMode::ObjectLinear: tc[c] = dot4(s.position.data(), g.object_plane.data()); break;
                    case TexGenMode::EyeLinear: tc[c] = dot4(eye, g.eye_plane.data()); break;
                    case TexGenMode::SphereMap: tc[c] = c < 2 ? sphere[c] : 0.0f; break;
                    case TexGenMode::NormalMap: tc[c] = c < 3 ? normal[c] : 0.0f; break;
                    case TexGenMode::ReflectionMap: tc[c] = c < 3 ? refl[c] : 0.0f; break;
                }
            }
        }
        float* out = &v.varying[kVaryingTexcoord + 4 * t.unit];
        if (t.matrix) {
            const auto& m = t.texture_matrix.m;
            for (int r = 0; r < 4; ++r) out[r] = ((tc[0] * m[r] + tc[1] * m[4 + r]) + tc[2] * m[8 + r]) + tc[3] * m[12 + r];
        } else {
            for (int c = 0; c < 4; ++c) out[c] = tc[c];
        }
    }
}

}  // namespace fixpipe
