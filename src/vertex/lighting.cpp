// Per-vertex lighting (GL 1.5 section 2.14.1) with llvmpipe's operation order (rules section 6).
//
// The order of every float operation below is deliberate: it follows the vertex program Mesa builds
// for fixed-function lighting, so that colours agree with Mesa to the last bit in most cases.
//   - Normalization is "dot, 1/sqrt, multiply"; dot products are ((x*x' + y*y') + z*z').
//   - Per light, primary += ambient term, then += diffuse term, then the specular term goes into
//     the secondary colour (separate specular) or the primary colour (single colour), each term
//     being (factor * light_colour_times_material) + accumulated.
//   - Attenuation: d from 1/sqrt(|VP|^2) and its reciprocal, 1 / ((k0*(r*d) + k1*d) + k2*(d*d)).
//   - Directional lights, an infinite viewer and a length-preserving modelview make Mesa light in
//     object space: the light direction and the viewer are taken back to object coordinates and
//     the normal is not transformed. We do the same, so that the float noise is Mesa's.
#include "vertex/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fixpipe {

namespace {

using V3 = std::array<float, 3>;

float dot3(const float a[3], const float b[3]) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
float dot3(const V3& a, const V3& b) { return dot3(a.data(), b.data()); }

// dot, 1/sqrt, multiply; a zero vector stays zero (as Mesa's CPU-side normalization does).
V3 normalized(const V3& v) {
    const float len2 = dot3(v, v);
    if (len2 == 0.0f) return v;
    const float r = 1.0f / std::sqrt(len2);
    return {v[0] * r, v[1] * r, v[2] * r};
}

bool near_zero(float v) { return v * v < 1e-6f * 1e-6f; }

// Rotation plus translation only (the upper 3x3 orthonormal within 1e-6, no projective row): the
// modelview preserves lengths. This is the test Mesa applies to matrices it has to analyse.
bool length_preserving(const Matrix& m) {
    if (m.at(3, 0) != 0.0f || m.at(3, 1) != 0.0f || m.at(3, 2) != 0.0f || m.at(3, 3) != 1.0f) return false;
    const float* c0 = &m.m[0];
    const float* c1 = &m.m[4];
    const float* c2 = &m.m[8];
    const float l0 = dot3(c0, c0), l1 = dot3(c1, c1), l2 = dot3(c2, c2);
    if (!near_zero(l0 - l1) || !near_zero(l0 - l2) || !near_zero(l0 - 1.0f)) return false;
    if (!near_zero(dot3(c0, c1))) return false;
    const V3 cross{c0[1] * c1[2] - c0[2] * c1[1], c0[2] * c1[0] - c0[0] * c1[2], c0[0] * c1[1] - c0[1] * c1[0]};
    const V3 diff{cross[0] - c2[0], cross[1] - c2[1], cross[2] - c2[2]};
    return dot3(diff, diff) < 1e-6f * 1e-6f;
}

bool diagonal3(const Matrix& m) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (r != c && m.at(r, c) != 0.0f) return false;
    return true;
}

// The upper 3x3 of the modelview's inverse, computed the way Mesa does for the common matrix
// kinds: a rotation's inverse is its transpose, a diagonal's the reciprocals; anything else a
// general inverse.
void inverse_upper3(const Matrix& m, bool preserving, float inv[3][3]) {
    if (preserving) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) inv[r][c] = m.at(c, r);
        return;
    }
    const bool affine = m.at(3, 0) == 0.0f && m.at(3, 1) == 0.0f && m.at(3, 2) == 0.0f && m.at(3, 3) == 1.0f;
    if (affine && diagonal3(m) && m.at(0, 0) != 0.0f && m.at(1, 1) != 0.0f && m.at(2, 2) != 0.0f) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) inv[r][c] = r == c ? 1.0f / m.at(r, r) : 0.0f;
        return;
    }
    Matrix full;
    if (!invert(m, full)) full = Matrix::identity();  // singular: normals pass unchanged
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) inv[r][c] = full.at(r, c);
}

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

}  // namespace

float lighting_pow(float x, float y) {
    if (x == 0.0f) return 0.0f;
    return std::pow(x, y);
}

void prepare_lighting(const LightingState& st, const Matrix& mv, bool normalize, bool rescale, bool color_material,
                      LightingSetup& out) {
    out.enabled = true;
    out.two_side = st.two_side;
    out.local_viewer = st.local_viewer;
    out.separate_specular = st.separate_specular;
    out.model_ambient = st.model_ambient;
    out.material = st.material;
    out.vertex_materials = st.vertex_materials.empty() ? nullptr : &st.vertex_materials;
    out.zero_shininess = true;
    auto check_zero = [&](const MaterialPair& m) {
        if (m.front.shininess != 0.0f || (st.two_side && m.back.shininess != 0.0f)) out.zero_shininess = false;
    };
    check_zero(st.material);
    for (const MaterialPair& m : st.vertex_materials) check_zero(m);
    out.color_material_front = out.color_material_back = 0;
    if (color_material) {
        const std::uint8_t bits = color_material_bits(st.color_material_mode);
        if (st.color_material_faces != MaterialFaces::Back) out.color_material_front = bits;
        if (st.color_material_faces != MaterialFaces::Front) out.color_material_back = bits;
    }

    bool any_positional = false;
    for (const LightSource& l : st.lights)
        if (l.enabled && l.position[3] != 0.0f) any_positional = true;
    const bool preserving = length_preserving(mv);
    // Mesa's object-space case (see the file comment).
    const bool object_space = preserving && !any_positional && !st.local_viewer;

    float inv[3][3];
    inverse_upper3(mv, preserving, inv);
    // n_eye = transpose(inverse) * n: normal_matrix[j][i] = inverse(j, i).
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) out.normal_matrix[j][i] = object_space ? (i == j ? 1.0f : 0.0f) : inv[j][i];
    out.normalize = normalize;
    out.rescale = rescale && !normalize && !object_space;
    out.rescale_factor = 1.0f;
    if (out.rescale && !preserving) {
        float f = (inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1]) + inv[2][2] * inv[2][2];
        if (f < 1e-12f) f = 1.0f;
        out.rescale_factor = 1.0f / std::sqrt(f);
    }
    // The viewer direction (0, 0, 1) in the lighting space: row 2 of the modelview in object space.
    const V3 eye_z = object_space ? V3{mv.at(2, 0), mv.at(2, 1), mv.at(2, 2)} : V3{0.0f, 0.0f, 1.0f};

    out.light_count = 0;
    for (const LightSource& l : st.lights) {
        if (!l.enabled) continue;
        PreparedLight& p = out.lights[out.light_count++];
        p.number = static_cast<int>(&l - st.lights.data());
        p.ambient = l.ambient;
        p.diffuse = l.diffuse;
        p.specular = l.specular;
        p.positional = l.position[3] != 0.0f;
        if (p.positional) {
            const float w = l.position[3];
            p.position = {l.position[0] / w, l.position[1] / w, l.position[2] / w};
        } else {
            V3 d{l.position[0], l.position[1], l.position[2]};
            if (object_space) {
                // inverse * (P, 0), the inverse of a rotation being its transpose.
                d = {(inv[0][0] * l.position[0] + inv[0][1] * l.position[1]) + inv[0][2] * l.position[2],
                     (inv[1][0] * l.position[0] + inv[1][1] * l.position[1]) + inv[1][2] * l.position[2],
                     (inv[2][0] * l.position[0] + inv[2][1] * l.position[1]) + inv[2][2] * l.position[2]};
            }
            p.direction = normalized(d);
            p.half_infinite = normalized(V3{p.direction[0] + eye_z[0], p.direction[1] + eye_z[1], p.direction[2] + eye_z[2]});
        }
        p.spot = l.spot_cutoff != 180.0f;
        p.spot_direction = normalized(l.spot_direction);
        if (object_space) {
            // Back to object coordinates: transpose(M) * s, as Mesa's CPU side does.
            const V3 e = p.spot_direction;
            for (int i = 0; i < 3; ++i) p.spot_direction[i] = (e[0] * mv.at(0, i) + e[1] * mv.at(1, i)) + e[2] * mv.at(2, i);
        }
        const double cosine = std::cos(static_cast<double>(l.spot_cutoff) * std::numbers::pi / 180.0);
        p.cos_cutoff = cosine < 0.0 ? 0.0f : static_cast<float>(cosine);
        p.spot_exponent = l.spot_exponent;
        p.k0 = l.constant_attenuation;
        p.k1 = l.linear_attenuation;
        p.k2 = l.quadratic_attenuation;
        p.attenuated = p.k0 != 1.0f || p.k1 != 0.0f || p.k2 != 0.0f;
    }
}

void transform_normal(const LightingSetup& s, const float n[3], float out[3]) {
    for (int i = 0; i < 3; ++i)
        out[i] = (n[0] * s.normal_matrix[0][i] + n[1] * s.normal_matrix[1][i]) + n[2] * s.normal_matrix[2][i];
    if (s.normalize) {
        const float len2 = dot3(out, out);
        const float r = 1.0f / std::sqrt(len2);
        for (int i = 0; i < 3; ++i) out[i] *= r;
    } else if (s.rescale) {
        for (int i = 0; i < 3; ++i) out[i] *= s.rescale_factor;
    }
}

namespace {

// Per light and vertex: what both faces share.
struct LightTerms {
    float nl = 0.0f, nh = 0.0f;  // front-face dot products
    float factor = 1.0f;         // attenuation * spot
    float attenuation = 1.0f, spot = 1.0f;  // the two parts of factor, for the tracer
    bool scaled = false;         // factor applies (positional light with attenuation or spot)
};

struct FaceInputs {
    const Material* material;
    std::uint8_t tracked;  // MaterialBits replaced by the vertex colour
};

// One face's colours. sign: +1 front, -1 back (negated dot products).
void light_face(const LightingSetup& s, const FaceInputs& face, const float color[4], const LightTerms* terms,
                float sign, float primary[4], float secondary[4], LightingExplanation* why) {
    const Material& m = *face.material;
    const float* ambient = (face.tracked & kMatAmbient) ? color : m.ambient.data();
    const float* diffuse = (face.tracked & kMatDiffuse) ? color : m.diffuse.data();
    const float* specular = (face.tracked & kMatSpecular) ? color : m.specular.data();
    const float* emission = (face.tracked & kMatEmission) ? color : m.emission.data();
    const float shininess = std::clamp(m.shininess, -128.0f, 128.0f);

    float col0[3], col1[3] = {0.0f, 0.0f, 0.0f};
    // Scene colour: emission + ambient material * light-model ambient.
    for (int c = 0; c < 3; ++c) col0[c] = s.model_ambient[c] * ambient[c] + emission[c];
    if (why) {
        for (int c = 0; c < 3; ++c) {
            why->emission[c] = emission[c];
            why->scene_ambient[c] = s.model_ambient[c] * ambient[c];
        }
        why->light_count = s.light_count;
        why->shininess = shininess;
    }
    float* spec_acc = s.separate_specular ? col1 : col0;

    for (int i = 0; i < s.light_count; ++i) {
        const PreparedLight& l = s.lights[i];
        const LightTerms& t = terms[i];
        const float nl = sign * t.nl, nh = sign * t.nh;
        float lit_a = 1.0f;
        float lit_d = nl > 0.0f ? nl : 0.0f;
        float lit_s;
        if (s.zero_shininess) lit_s = nl > 0.0f ? 1.0f : 0.0f;
        else lit_s = nl > 0.0f ? lighting_pow(nh > 0.0f ? nh : 0.0f, shininess) : 0.0f;
        if (t.scaled) {
            lit_a = t.factor;
            lit_d *= t.factor;
            lit_s *= t.factor;
        }
        for (int c = 0; c < 3; ++c) {
            const float amb = l.ambient[c] * ambient[c];
            const float dif = l.diffuse[c] * diffuse[c];
            const float spe = l.specular[c] * specular[c];
            col0[c] = t.scaled ? lit_a * amb + col0[c] : amb + col0[c];
            col0[c] = lit_d * dif + col0[c];
            spec_acc[c] = lit_s * spe + spec_acc[c];
            if (why) {
                LightContribution& w = why->light[i];
                w.ambient[c] = t.scaled ? lit_a * amb : amb;
                w.diffuse[c] = lit_d * dif;
                w.specular[c] = lit_s * spe;
            }
        }
        if (why) {
            LightContribution& w = why->light[i];
            w.number = l.number;
            w.n_dot_l = nl;
            w.n_dot_h = nh;
            w.attenuation = t.attenuation;
            w.spot = t.spot;
        }
    }
    for (int c = 0; c < 3; ++c) {
        primary[c] = clamp01(col0[c]);
        secondary[c] = clamp01(col1[c]);
    }
    primary[3] = clamp01(diffuse[3]);
    secondary[3] = 0.0f;
}

}  // namespace

void shade_vertex(const LightingSetup& s, const float eye[4], const float normal[3], const float color[4],
                  std::uint32_t material_index, LitColors& out, LightingExplanation* why) {
    float n[3];
    transform_normal(s, normal, n);
    if (why) for (int c = 0; c < 3; ++c) why->normal[c] = n[c];

    V3 pos{eye[0], eye[1], eye[2]};
    if (eye[3] != 1.0f && eye[3] != 0.0f) pos = {eye[0] / eye[3], eye[1] / eye[3], eye[2] / eye[3]};
    V3 eye_hat{};
    if (s.local_viewer) eye_hat = normalized(pos);

    LightTerms terms[limits::kMaxLights];
    for (int i = 0; i < s.light_count; ++i) {
        const PreparedLight& l = s.lights[i];
        LightTerms& t = terms[i];
        V3 vp, half;
        if (l.positional) {
            vp = {l.position[0] - pos[0], l.position[1] - pos[1], l.position[2] - pos[2]};
            const float dist2 = dot3(vp, vp);
            const float r = 1.0f / std::sqrt(dist2);
            vp = {vp[0] * r, vp[1] * r, vp[2] * r};
            float factor = 1.0f;
            if (l.spot) {
                const float sd = (-vp[0] * l.spot_direction[0] + -vp[1] * l.spot_direction[1]) + -vp[2] * l.spot_direction[2];
                const float inside = l.cos_cutoff < sd ? 1.0f : 0.0f;
                factor = inside * lighting_pow(std::fabs(sd), l.spot_exponent);
                t.spot = factor;
                t.scaled = true;
            }
            if (l.attenuated) {
                const float d = 1.0f / r;
                const float denom = (l.k0 * (r * d) + l.k1 * d) + l.k2 * (d * d);
                const float att = 1.0f / denom;
                t.attenuation = att;
                factor = l.spot ? att * factor : att;
                t.scaled = true;
            }
            t.factor = factor;
            if (s.local_viewer) half = normalized(V3{vp[0] - eye_hat[0], vp[1] - eye_hat[1], vp[2] - eye_hat[2]});
            else half = normalized(V3{vp[0], vp[1], vp[2] + 1.0f});
        } else {
            vp = l.direction;
            // Directional lights are never attenuated, but a spot still applies (the spec's rule,
            // and Mesa's).
            if (l.spot) {
                const float sd = (-vp[0] * l.spot_direction[0] + -vp[1] * l.spot_direction[1]) + -vp[2] * l.spot_direction[2];
                t.factor = (l.cos_cutoff < sd ? 1.0f : 0.0f) * lighting_pow(std::fabs(sd), l.spot_exponent);
                t.spot = t.factor;
                t.scaled = true;
            }
            if (s.local_viewer) half = normalized(V3{vp[0] - eye_hat[0], vp[1] - eye_hat[1], vp[2] - eye_hat[2]});
            else half = l.half_infinite;
        }
        t.nl = dot3(n, vp.data());
        t.nh = dot3(n, half.data());
    }

    const MaterialPair& mat = s.vertex_materials ? (*s.vertex_materials)[material_index] : s.material;
    light_face(s, FaceInputs{&mat.front, s.color_material_front}, color, terms, 1.0f, out.front_primary,
               out.front_secondary, why);
    if (s.two_side)
        light_face(s, FaceInputs{&mat.back, s.color_material_back}, color, terms, -1.0f, out.back_primary,
                   out.back_secondary, nullptr);
}

}  // namespace fixpipe
