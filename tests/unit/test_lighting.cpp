// Fixed-function lighting (GL 1.5 section 2.14.1) on the vertex stage's output, in float.
//
// State is set through the GL entry points (so positions and spot directions go through the
// modelview at call time), then one vertex is run through the vertex stage exactly as a draw would
// run it. Expected colours come from an independent double-precision evaluation of the
// specification's equation (RefLight / reference() below), written from the spec, not from
// vertex/lighting.cpp.
//
// Tolerance: fixpipe evaluates in float in Mesa's operation order; the reference in double. Some
// 30 rounded float operations per term, amplified at most ~50x by a shininess or spot exponent,
// stay below 1e-5 on values in [0, 1] (a float ulp at 1 is 6e-8); 1e-5 is also 400x smaller than
// one 8-bit colour level, so a real mistake in any term cannot hide inside it.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

#include "state/context.hpp"
#include "test_support.hpp"
#include "vertex/lighting.hpp"
#include "vertex/transform.hpp"

namespace {

constexpr double kTol = 1e-5;  // see the file comment

using D3 = std::array<double, 3>;
using D4 = std::array<double, 4>;

D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(const D3& a) {
    const double l = std::sqrt(dot(a, a));
    return {a[0] / l, a[1] / l, a[2] / l};
}

struct RefMaterial {
    D4 ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
    double shininess = 0;
};

struct RefLight {
    D4 position{0, 0, 1, 0};  // eye coordinates
    D4 ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
    D3 spot_direction{0, 0, -1};  // eye coordinates
    double spot_exponent = 0, spot_cutoff = 180, k0 = 1, k1 = 0, k2 = 0;
};

struct RefScene {
    std::vector<RefLight> lights;
    RefMaterial front, back;
    D4 model_ambient{0.2, 0.2, 0.2, 1};
    bool local_viewer = false;
};

struct RefColors {
    D4 primary, secondary;
};

double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

// GL 1.5 equation 2.x for one face: n is the eye-space normal used for that face (already negated
// for the back face), v the eye-space vertex.
RefColors reference(const RefScene& s, const RefMaterial& m, const D3& n, const D3& v, bool separate) {
    D3 c{}, spec{};
    for (int k = 0; k < 3; ++k) c[k] = m.emission[k] + m.ambient[k] * s.model_ambient[k];
    for (const RefLight& l : s.lights) {
        D3 vp;
        double att = 1;
        if (l.position[3] != 0) {
            const D3 p{l.position[0] / l.position[3], l.position[1] / l.position[3], l.position[2] / l.position[3]};
            const D3 d = sub(p, v);
            const double dist = std::sqrt(dot(d, d));
            att = 1.0 / (l.k0 + l.k1 * dist + l.k2 * dist * dist);
            vp = unit(d);
        } else {
            vp = unit(D3{l.position[0], l.position[1], l.position[2]});
        }
        double spot = 1;
        if (l.spot_cutoff != 180) {
            const double sd = dot(D3{-vp[0], -vp[1], -vp[2]}, unit(l.spot_direction));
            const double cos_cut = std::cos(l.spot_cutoff * 3.14159265358979323846 / 180.0);
            spot = sd >= cos_cut ? std::pow(sd, l.spot_exponent) : 0.0;
        }
        const D3 eye_dir = s.local_viewer ? unit(D3{-v[0], -v[1], -v[2]}) : D3{0, 0, 1};
        const D3 h = unit(D3{vp[0] + eye_dir[0], vp[1] + eye_dir[1], vp[2] + eye_dir[2]});
        const double nl = dot(n, vp);
        const double nh = dot(n, h);
        const double f = nl > 0 ? 1.0 : 0.0;
        const double spec_pow = f != 0 ? (nh > 0 ? std::pow(nh, m.shininess) : (m.shininess == 0 ? 1.0 : 0.0)) : 0.0;
        for (int k = 0; k < 3; ++k) {
            c[k] += att * spot * (m.ambient[k] * l.ambient[k] + std::max(nl, 0.0) * m.diffuse[k] * l.diffuse[k]);
            spec[k] += att * spot * spec_pow * m.specular[k] * l.specular[k];
        }
    }
    RefColors out;
    for (int k = 0; k < 3; ++k) {
        out.primary[k] = clamp01(separate ? c[k] : c[k] + spec[k]);
        out.secondary[k] = separate ? clamp01(spec[k]) : 0.0;
    }
    out.primary[3] = clamp01(m.diffuse[3]);
    out.secondary[3] = 0;
    return out;
}

// The vertex stage's colours for one vertex under the current context's state.
struct StageOutput {
    std::array<float, 4> primary, secondary, back_primary, back_secondary;
};

StageOutput run_one(const std::array<float, 4>& position, const std::array<float, 3>& normal,
                    const std::array<float, 4>& color = {1, 1, 1, 1}, std::uint32_t material = 0) {
    fixpipe::Context& ctx = *fixpipe::current_context();
    fixpipe::LightingSetup setup;
    fixpipe::prepare_lighting(ctx.lighting, ctx.modelview.top(), ctx.normalize, ctx.rescale_normal,
                              ctx.color_material_enabled, setup);
    fixpipe::VertexStageState vs;
    vs.modelview = ctx.modelview.top();
    vs.modelview_projection = fixpipe::multiply(ctx.projection.top(), ctx.modelview.top());
    vs.lighting = &setup;
    fixpipe::SubmittedVertex sv{};
    sv.position = position;
    sv.color = color;
    sv.normal = normal;
    sv.edge_flag = true;
    sv.material = material;
    fixpipe::VertexBatch batch{sv};
    std::vector<fixpipe::PipelineVertex> out;
    fixpipe::run_vertex_stage(vs, batch, out);
    StageOutput r;
    for (int c = 0; c < 4; ++c) {
        r.primary[c] = out[0].varying[fixpipe::kVaryingColor + c];
        r.secondary[c] = out[0].varying[fixpipe::kVaryingSecondary + c];
        r.back_primary[c] = out[0].back_color[c];
        r.back_secondary[c] = out[0].back_color[4 + c];
    }
    return r;
}

void check_color(const std::array<float, 4>& got, const D4& want) {
    for (int c = 0; c < 4; ++c) {
        INFO("channel " << c << ": got " << got[c] << ", want " << want[c]);
        CHECK(std::fabs(got[c] - want[c]) <= kTol);
    }
}

void light4(GLenum light, GLenum pname, float a, float b, float c, float d) {
    const GLfloat v[4] = {a, b, c, d};
    glLightfv(light, pname, v);
}
void material4(GLenum face, GLenum pname, float a, float b, float c, float d) {
    const GLfloat v[4] = {a, b, c, d};
    glMaterialfv(face, pname, v);
}

D4 d4(float a, float b, float c, float d) { return {a, b, c, d}; }

// Light 0 with only the named terms, everything else zero; returns the matching reference light.
RefLight setup_light0(const D4& position, const D4& ambient, const D4& diffuse, const D4& specular) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, float(position[0]), float(position[1]), float(position[2]), float(position[3]));
    light4(GL_LIGHT0, GL_AMBIENT, float(ambient[0]), float(ambient[1]), float(ambient[2]), float(ambient[3]));
    light4(GL_LIGHT0, GL_DIFFUSE, float(diffuse[0]), float(diffuse[1]), float(diffuse[2]), float(diffuse[3]));
    light4(GL_LIGHT0, GL_SPECULAR, float(specular[0]), float(specular[1]), float(specular[2]), float(specular[3]));
    RefLight l;
    l.position = position;
    l.ambient = ambient;
    l.diffuse = diffuse;
    l.specular = specular;
    return l;
}

}  // namespace

TEST_CASE("lighting: state defaults are the specification's (tables 6.9-6.11)") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLfloat v[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    CHECK(v[0] == 1.0f); CHECK(v[3] == 1.0f);
    glGetLightfv(GL_LIGHT0, GL_SPECULAR, v);
    CHECK(v[1] == 1.0f);
    glGetLightfv(GL_LIGHT3, GL_DIFFUSE, v);
    CHECK(v[0] == 0.0f); CHECK(v[3] == 1.0f);
    glGetLightfv(GL_LIGHT5, GL_AMBIENT, v);
    CHECK(v[0] == 0.0f); CHECK(v[3] == 1.0f);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    CHECK(v[0] == 0.0f); CHECK(v[2] == 1.0f); CHECK(v[3] == 0.0f);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    CHECK(v[2] == -1.0f);
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, v);
    CHECK(v[0] == 180.0f);
    glGetLightfv(GL_LIGHT1, GL_CONSTANT_ATTENUATION, v);
    CHECK(v[0] == 1.0f);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    CHECK(v[0] == 0.2f); CHECK(v[3] == 1.0f);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    CHECK(v[2] == 0.8f);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    CHECK(v[0] == 0.0f);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    CHECK(v[0] == 0.2f); CHECK(v[3] == 1.0f);
    GLint i = -1;
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &i);
    CHECK(i == GL_SINGLE_COLOR);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &i);
    CHECK(i == GL_FRONT_AND_BACK);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &i);
    CHECK(i == GL_AMBIENT_AND_DIFFUSE);
    CHECK(glIsEnabled(GL_LIGHT0) == GL_FALSE);
    glEnable(GL_LIGHT7);
    CHECK(glIsEnabled(GL_LIGHT7) == GL_TRUE);
    GLboolean b = GL_TRUE;
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    CHECK(b == GL_FALSE);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("lighting: positions and spot directions are transformed by the modelview at call time") {
    fixpipe::test::OffscreenContext c(4, 4);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    light4(GL_LIGHT2, GL_POSITION, 1, 0, 0.5f, 1);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0, 1, 0, 0);
    glLoadIdentity();  // later changes do not move the light
    GLfloat v[4];
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    CHECK(v[0] == 3.0f); CHECK(v[1] == 2.0f); CHECK(v[2] == 4.0f); CHECK(v[3] == 1.0f);
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v);  // upper 3x3 only: no translation
    CHECK(v[0] == 0.0f); CHECK(v[1] == 2.0f); CHECK(v[2] == 0.0f);
}

TEST_CASE("lighting: scene ambient and emission") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0, 0, 1, 0), d4(0, 0, 0, 1), d4(0, 0, 0, 1), d4(0, 0, 0, 1)));
    const GLfloat lm[4] = {0.3f, 0.5f, 0.7f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lm);
    s.model_ambient = d4(0.3f, 0.5f, 0.7f, 1);
    material4(GL_FRONT, GL_AMBIENT, 0.5f, 0.4f, 0.2f, 1);
    material4(GL_FRONT, GL_EMISSION, 0.1f, 0.2f, 0.05f, 1);
    material4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 0.625f);
    s.front.ambient = d4(0.5f, 0.4f, 0.2f, 1);
    s.front.emission = d4(0.1f, 0.2f, 0.05f, 1);
    s.front.diffuse = d4(0, 0, 0, 0.625f);
    const StageOutput o = run_one({0, 0, 0, 1}, {0, 0, 1});
    const RefColors want = reference(s, s.front, {0, 0, 1}, {0, 0, 0}, false);
    check_color(o.primary, want.primary);
    CHECK(o.primary[0] == doctest::Approx(0.1f + 0.5f * 0.3f).epsilon(1e-6));
    CHECK(o.primary[3] == 0.625f);  // alpha is the diffuse material's
}

TEST_CASE("lighting: light ambient and diffuse follow n.L, clamped at zero") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(1, 2, 2, 0), d4(0.25f, 0.125f, 0.5f, 1), d4(0.9f, 0.6f, 0.3f, 1), d4(0, 0, 0, 1)));
    s.model_ambient = d4(0.2f, 0.2f, 0.2f, 1);
    for (const std::array<float, 3>& n : {std::array<float, 3>{0, 0, 1}, {0.6f, 0, 0.8f}, {0, -0.8f, 0.6f}, {0, 0, -1}}) {
        const StageOutput o = run_one({0.5f, -0.25f, -2, 1}, n);
        check_color(o.primary, reference(s, s.front, {n[0], n[1], n[2]}, {0.5, -0.25, -2}, false).primary);
    }
    // n.L = 2/3 for n = (0,0,1): diffuse 0.8*0.9*2/3 on red, plus both ambients.
    const StageOutput o = run_one({0, 0, 0, 1}, {0, 0, 1});
    CHECK(o.primary[0] == doctest::Approx(0.2 * 0.2 + 0.2 * 0.25 + 0.8 * 0.9 * 2.0 / 3.0).epsilon(1e-6));
}

TEST_CASE("lighting: specular with the half vector, shininess, and zero when n.L <= 0") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0.3f, 0.4f, 1, 0), d4(0, 0, 0, 1), d4(0, 0, 0, 1), d4(1, 0.8f, 0.6f, 1)));
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.5f, 1);
    s.front.specular = d4(0.9f, 0.9f, 0.5f, 1);
    for (float shininess : {0.0f, 1.0f, 7.5f, 50.0f, 128.0f}) {
        glMaterialf(GL_FRONT, GL_SHININESS, shininess);
        s.front.shininess = shininess;
        for (const std::array<float, 3>& n : {std::array<float, 3>{0, 0, 1}, {0.28f, 0.96f, 0}, {0.6f, 0, 0.8f}}) {
            INFO("shininess " << shininess << " normal " << n[0] << "," << n[1] << "," << n[2]);
            const StageOutput o = run_one({0, 0, -1, 1}, n);
            check_color(o.primary, reference(s, s.front, {n[0], n[1], n[2]}, {0, 0, -1}, false).primary);
        }
    }
    // Facing away from the light: no specular even though n.H > 0 would hold for a grazing normal.
    glMaterialf(GL_FRONT, GL_SHININESS, 1.0f);
    const StageOutput o = run_one({0, 0, -1, 1}, {-0.6f, -0.8f, 0.0f});
    CHECK(o.primary[0] == 0.0f);
}

TEST_CASE("lighting: each attenuation factor of a positional light") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    RefLight l = setup_light0(d4(1, 2, 3, 1), d4(0.2f, 0.2f, 0.2f, 1), d4(0.7f, 0.7f, 0.7f, 1), d4(0.5f, 0.5f, 0.5f, 1));
    material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    s.front.specular = d4(1, 1, 1, 1);
    s.front.shininess = 10;
    struct K { float k0, k1, k2; };
    for (const K k : {K{1, 0, 0}, K{2.5f, 0, 0}, K{0, 0.5f, 0}, K{0, 0, 0.25f}, K{0.5f, 0.3f, 0.1f}}) {
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k.k0);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k.k1);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k.k2);
        l.k0 = k.k0; l.k1 = k.k1; l.k2 = k.k2;
        s.lights = {l};
        INFO("k = " << k.k0 << ", " << k.k1 << ", " << k.k2);
        const StageOutput o = run_one({0, 0, -1, 1}, {0, 0.6f, 0.8f});
        check_color(o.primary, reference(s, s.front, {0, 0.6, 0.8}, {0, 0, -1}, false).primary);
    }
    // Distance 5 (from (1,2,3) to (1,2,-2)): 1/(0 + 0 + 0.25*25) scales the ambient term alone.
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25f);
    const StageOutput o = run_one({1, 2, -2, 1}, {0, 0, -1});  // faces away: ambient only
    CHECK(o.primary[0] == doctest::Approx(0.2 * 0.2 / 6.25).epsilon(1e-6));
}

TEST_CASE("lighting: spot cutoff and exponent, positional and directional") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    RefLight l = setup_light0(d4(0, 0, 2, 1), d4(0.1f, 0.1f, 0.1f, 1), d4(1, 1, 1, 1), d4(0, 0, 0, 1));
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    l.spot_direction = {0, 0, -1};
    l.spot_cutoff = 30;
    for (float e : {0.0f, 1.0f, 16.0f, 128.0f}) {
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e);
        l.spot_exponent = e;
        s.lights = {l};
        // Vertices at 0, 20 and 40 degrees off the spot axis (the last one outside the cone).
        for (float x : {0.0f, 0.7279404f, 1.6781993f}) {
            INFO("exponent " << e << " x " << x);
            const StageOutput o = run_one({x, 0, 0, 1}, {0, 0, 1});
            check_color(o.primary, reference(s, s.front, {0, 0, 1}, {x, 0, 0}, false).primary);
        }
    }
    CHECK(run_one({1.6781993f, 0, 0, 1}, {0, 0, 1}).primary[0] == 0.0f);  // outside: not even ambient
    // A directional light's spot uses the light direction: cutoff 5 around -x, light from +z: dark.
    light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1, 0, 0, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 5);
    CHECK(run_one({0, 0, 0, 1}, {0, 0, 1}).primary[1] == 0.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.05f, 0, -1, 0);  // 2.9 degrees off: lit
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
    l.position = {0, 0, 1, 0};
    l.spot_direction = {0.05, 0, -1};
    l.spot_cutoff = 5;
    l.spot_exponent = 2;
    s.lights = {l};
    check_color(run_one({0, 0, 0, 1}, {0, 0, 1}).primary, reference(s, s.front, {0, 0, 1}, {0, 0, 0}, false).primary);
}

TEST_CASE("lighting: local viewer uses the direction to the eye in the half vector") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    s.lights.push_back(setup_light0(d4(0.5f, 1, 1, 0), d4(0, 0, 0, 1), d4(0, 0, 0, 1), d4(1, 1, 1, 1)));
    material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    s.front.specular = d4(1, 1, 1, 1);
    s.front.shininess = 20;
    const std::array<float, 4> p{1.5f, -0.5f, -2, 1};
    const std::array<float, 3> n{0.0f, 0.6f, 0.8f};
    const StageOutput infinite = run_one(p, n);
    check_color(infinite.primary, reference(s, s.front, {0, 0.6, 0.8}, {1.5, -0.5, -2}, false).primary);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    s.local_viewer = true;
    const StageOutput local = run_one(p, n);
    check_color(local.primary, reference(s, s.front, {0, 0.6, 0.8}, {1.5, -0.5, -2}, false).primary);
    CHECK(std::fabs(local.primary[0] - infinite.primary[0]) > 0.01f);  // the viewer model matters here
    // Positional light with a local viewer too.
    light4(GL_LIGHT0, GL_POSITION, -1, 2, 1, 1);
    s.lights[0].position = {-1, 2, 1, 1};
    check_color(run_one(p, n).primary, reference(s, s.front, {0, 0.6, 0.8}, {1.5, -0.5, -2}, false).primary);
}

TEST_CASE("lighting: two-sided lighting lights the back with the negated normal and back material") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0.2f, 0.3f, 1, 0), d4(0.1f, 0.1f, 0.1f, 1), d4(1, 1, 1, 1), d4(1, 1, 1, 1)));
    material4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.7f, 0.3f, 1);
    material4(GL_BACK, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 0.5f);
    material4(GL_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 12);
    s.front.diffuse = d4(0.2f, 0.7f, 0.3f, 1);
    s.back.diffuse = d4(0.8f, 0.3f, 0.2f, 0.5f);
    s.back.specular = d4(0.5f, 0.5f, 0.5f, 1);
    s.back.shininess = 12;
    const std::array<float, 3> n{0.0f, -0.6f, -0.8f};  // faces away from the light
    StageOutput o = run_one({0, 0, -1, 1}, n);
    check_color(o.back_primary, reference(s, s.front, {0, -0.6, -0.8}, {0, 0, -1}, false).primary);  // one-sided: copies
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    o = run_one({0, 0, -1, 1}, n);
    check_color(o.primary, reference(s, s.front, {0, -0.6, -0.8}, {0, 0, -1}, false).primary);
    check_color(o.back_primary, reference(s, s.back, {0, 0.6, 0.8}, {0, 0, -1}, false).primary);
    CHECK(o.back_primary[3] == 0.5f);
    CHECK(o.back_primary[0] > o.primary[0] + 0.3f);
}

TEST_CASE("lighting: pixels of two-sided lighting follow window-space facing") {
    fixpipe::test::OffscreenContext c(8, 8, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    material4(GL_FRONT, GL_DIFFUSE, 1, 0, 0, 1);
    material4(GL_BACK, GL_DIFFUSE, 0, 0, 1, 1);
    glNormal3f(0, 0, 1);  // towards the light (0,0,1): the front is lit; the back sees -n, unlit
    glBegin(GL_TRIANGLES);  // counter-clockwise: front, left half
    glVertex2f(-1, -1); glVertex2f(0, -1); glVertex2f(-1, 1);
    glEnd();
    glNormal3f(0, 0, -1);  // clockwise (back) with n away from the light: -n faces it, blue
    glBegin(GL_TRIANGLES);
    glVertex2f(0.25f, -1); glVertex2f(0.25f, 1); glVertex2f(1, -1);
    glEnd();
    CHECK(c.at(1, 2)[0] == 255); CHECK(c.at(1, 2)[2] == 0);
    CHECK(c.at(6, 2)[0] == 0); CHECK(c.at(6, 2)[2] == 255);
}

TEST_CASE("lighting: every colour material mode and face") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0.3f, 0.4f, 1, 0), d4(0.3f, 0.3f, 0.3f, 1), d4(0.8f, 0.8f, 0.8f, 1), d4(1, 1, 1, 1)));
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.25f, 0.25f, 0.25f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 5);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    s.front.specular = s.back.specular = d4(0.25f, 0.25f, 0.25f, 1);
    s.front.shininess = s.back.shininess = 5;
    const std::array<float, 4> col{0.9f, 0.5f, 0.1f, 0.75f};
    const D4 dcol{0.9f, 0.5f, 0.1f, 0.75f};
    const std::array<float, 3> n{0.0f, 0.6f, 0.8f};
    const GLenum modes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
    glColor4f(col[0], col[1], col[2], col[3]);
    for (GLenum face : {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK}) {
        for (GLenum mode : modes) {
            // Enabling the tracking copies the current colour into the tracked terms of the state;
            // start each case from the baseline material.
            glDisable(GL_COLOR_MATERIAL);
            material4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
            material4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
            material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.25f, 0.25f, 0.25f, 1);
            material4(GL_FRONT_AND_BACK, GL_EMISSION, 0, 0, 0, 1);
            glColorMaterial(face, mode);
            glEnable(GL_COLOR_MATERIAL);
            RefMaterial front = s.front, back = s.back;
            for (RefMaterial* m : {&front, &back}) {
                const bool tracked = face == GL_FRONT_AND_BACK || (face == GL_FRONT) == (m == &front);
                if (!tracked) continue;
                if (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) m->ambient = dcol;
                if (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) m->diffuse = dcol;
                if (mode == GL_SPECULAR) m->specular = dcol;
                if (mode == GL_EMISSION) m->emission = dcol;
            }
            INFO("face " << face << " mode " << mode);
            const StageOutput o = run_one({0, 0, -1, 1}, n, col);
            check_color(o.primary, reference(s, front, {0, 0.6, 0.8}, {0, 0, -1}, false).primary);
            check_color(o.back_primary, reference(s, back, {0, -0.6, -0.8}, {0, 0, -1}, false).primary);
        }
    }
}

TEST_CASE("lighting: colour material keeps the material in step with glColor (as Mesa)") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLfloat v[4];
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);  // takes the current colour at once
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    CHECK(v[0] == 0.1f); CHECK(v[3] == 0.4f);
    glGetMaterialfv(GL_BACK, GL_EMISSION, v);
    CHECK(v[0] == 0.0f);  // back not tracked
    glColor4f(0.5f, 0.6f, 0.7f, 0.8f);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0.9f, 0.9f, 0.9f, 0.9f);  // no longer tracked
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    CHECK(v[0] == 0.5f); CHECK(v[3] == 0.8f);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    CHECK(v[0] == 0.8f);  // disabled: glColorMaterial alone copies nothing
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("lighting: GL_NORMALIZE and GL_RESCALE_NORMAL under a scaled modelview") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    s.lights.push_back(setup_light0(d4(0, 0, 1, 0), d4(0, 0, 0, 1), d4(1, 1, 1, 1), d4(0, 0, 0, 1)));
    material4(GL_FRONT, GL_DIFFUSE, 0.25f, 0.25f, 0.25f, 1);  // n.L up to 4 stays below 1 after clamping
    s.front.diffuse = d4(0.25f, 0.25f, 0.25f, 1);
    glMatrixMode(GL_MODELVIEW);
    glScalef(0.5f, 0.5f, 0.5f);  // normals by the inverse transpose: length x2
    const std::array<float, 3> n{0.0f, 0.6f, 0.8f};
    // Neither: the doubled normal doubles the diffuse term (the spec does not renormalize).
    StageOutput o = run_one({0, 0, -1, 1}, n);
    CHECK(o.primary[0] == doctest::Approx(0.25 * 2 * 0.8).epsilon(1e-6));
    glEnable(GL_RESCALE_NORMAL);
    o = run_one({0, 0, -1, 1}, n);
    check_color(o.primary, reference(s, s.front, {0, 0.6, 0.8}, {0, 0, -0.5}, false).primary);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_NORMALIZE);
    o = run_one({0, 0, -1, 1}, n);
    check_color(o.primary, reference(s, s.front, {0, 0.6, 0.8}, {0, 0, -0.5}, false).primary);
    // Non-uniform scale: rescale is not enough, normalize is. Inverse transpose of diag(1, 4, 0.5)
    // maps (0, 0.6, 0.8) to (0, 0.15, 1.6).
    glLoadIdentity();
    glScalef(1, 4, 0.5f);
    const D3 expected = unit(D3{0, 0.15, 1.6});
    o = run_one({0, 0, -1, 1}, n);
    check_color(o.primary, reference(s, s.front, expected, {0, 0, -0.5}, false).primary);
    glDisable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);  // rescale by 1/|third row of the inverse| = 0.5: (0, 0.075, 0.8)
    o = run_one({0, 0, -1, 1}, n);
    CHECK(o.primary[0] == doctest::Approx(0.25 * 0.8).epsilon(1e-6));
}

TEST_CASE("lighting: rotated modelview, eye-space normals and the object-space shortcut agree") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.model_ambient = d4(0, 0, 0, 1);
    const GLfloat zero[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    s.lights.push_back(setup_light0(d4(0.2f, 0.5f, 1, 0), d4(0, 0, 0, 1), d4(1, 1, 1, 1), d4(1, 1, 1, 1)));
    material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 8);
    s.front.specular = d4(0.5f, 0.5f, 0.5f, 1);
    s.front.shininess = 8;
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.5f, 0, -3);
    glRotatef(30, 1, 1, 0);  // length preserving: lighting happens in object space
    fixpipe::Context& ctx = *fixpipe::current_context();
    const fixpipe::Matrix& m = ctx.modelview.top();
    const std::array<float, 3> n{0.36f, 0.48f, 0.8f};
    D3 ne{};
    for (int r = 0; r < 3; ++r) ne[r] = m.at(r, 0) * n[0] + m.at(r, 1) * n[1] + m.at(r, 2) * n[2];
    D3 ve{};
    for (int r = 0; r < 3; ++r) ve[r] = m.at(r, 0) * 0.1 + m.at(r, 1) * 0.2 + m.at(r, 3);
    const StageOutput o = run_one({0.1f, 0.2f, 0, 1}, n);
    check_color(o.primary, reference(s, s.front, ne, ve, false).primary);
    // A positional light forces eye space: same check.
    light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 1);
    s.lights[0].position = {0, 0, 0, 1};
    for (int r = 0; r < 3; ++r) s.lights[0].position[r] = m.at(r, 0) + m.at(r, 1) + m.at(r, 2) + m.at(r, 3);
    check_color(run_one({0.1f, 0.2f, 0, 1}, n).primary, reference(s, s.front, ne, ve, false).primary);
}

TEST_CASE("lighting: separate specular goes to the secondary colour") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0.3f, 0.3f, 1, 0), d4(0.1f, 0.1f, 0.1f, 1), d4(0.6f, 0.2f, 0.2f, 1), d4(1, 1, 1, 1)));
    material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 4);
    s.front.specular = d4(0.7f, 0.7f, 0.7f, 1);
    s.front.shininess = 4;
    const std::array<float, 3> n{0.0f, 0.28f, 0.96f};
    StageOutput o = run_one({0, 0, -1, 1}, n);
    RefColors single = reference(s, s.front, {0, 0.28, 0.96}, {0, 0, -1}, false);
    check_color(o.primary, single.primary);
    check_color(o.secondary, d4(0, 0, 0, 0));
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    o = run_one({0, 0, -1, 1}, n);
    const RefColors sep = reference(s, s.front, {0, 0.28, 0.96}, {0, 0, -1}, true);
    check_color(o.primary, sep.primary);
    check_color(o.secondary, sep.secondary);
    CHECK(o.secondary[1] > 0.3f);
    CHECK(std::fabs((o.primary[1] + o.secondary[1]) - single.primary[1]) <= kTol);
}

TEST_CASE("lighting: separate specular is added after the primary colour in the fragment stage") {
    fixpipe::test::OffscreenContext c(4, 4, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    material4(GL_FRONT, GL_DIFFUSE, 0.5f, 0, 0, 1);
    material4(GL_FRONT, GL_SPECULAR, 0, 0.25f, 0, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glNormal3f(0, 0, 1);  // n.L = n.H = 1: primary (0.5, 0, 0), secondary (0, 0.25, 0)
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3);
    glEnd();
    CHECK(c.at(1, 1)[0] == 128);  // round_half_even(0.5 * 255)
    CHECK(c.at(1, 1)[1] == 64);   // round(0.25 * 255) = 63.75
    CHECK(c.at(1, 1)[2] == 0);
}

TEST_CASE("lighting: glMaterial between glBegin and glEnd gives per-vertex materials") {
    fixpipe::test::OffscreenContext c(4, 4);
    RefScene s;
    s.lights.push_back(setup_light0(d4(0, 0, 1, 0), d4(0, 0, 0, 1), d4(1, 1, 1, 1), d4(0, 0, 0, 1)));
    fixpipe::Context& ctx = *fixpipe::current_context();
    material4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);  // the material current at glBegin
    material4(GL_FRONT, GL_DIFFUSE, 1, 0, 0, 1);
    glVertex3f(1, 0, 0);
    material4(GL_FRONT, GL_EMISSION, 0, 0, 0.5f, 1);
    glVertex3f(0, 1, 0);
    REQUIRE(ctx.immediate.batch.size() == 3);
    const std::uint32_t m0 = ctx.immediate.batch[0].material, m1 = ctx.immediate.batch[1].material,
                        m2 = ctx.immediate.batch[2].material;
    std::array<StageOutput, 3> out;
    const std::uint32_t idx[3] = {m0, m1, m2};
    for (int i = 0; i < 3; ++i) out[i] = run_one({0, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1}, idx[i]);
    glEnd();
    RefMaterial a, b, cm;
    a.diffuse = d4(0.5f, 0.5f, 0.5f, 1);
    b.diffuse = d4(1, 0, 0, 1);
    cm = b;
    cm.emission = d4(0, 0, 0.5f, 1);
    check_color(out[0].primary, reference(s, a, {0, 0, 1}, {0, 0, 0}, false).primary);
    check_color(out[1].primary, reference(s, b, {0, 0, 1}, {0, 0, 0}, false).primary);
    check_color(out[2].primary, reference(s, cm, {0, 0, 1}, {0, 0, 0}, false).primary);
    // After glEnd the last material is the current one, and a new primitive starts without
    // per-vertex materials.
    GLfloat v[4];
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    CHECK(v[2] == 0.5f);
    glBegin(GL_POINTS);
    CHECK(ctx.lighting.vertex_materials.empty());
    glEnd();
}

TEST_CASE("lighting: colours are clamped to [0, 1]") {
    fixpipe::test::OffscreenContext c(4, 4);
    setup_light0(d4(0, 0, 1, 0), d4(2, 2, 2, 1), d4(3, 3, 3, 1), d4(0, 0, 0, 1));
    material4(GL_FRONT, GL_EMISSION, -5, 0.25f, 0, 1);
    material4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1.5f);
    const StageOutput o = run_one({0, 0, 0, 1}, {0, 0, 1});
    CHECK(o.primary[0] == 0.0f);
    CHECK(o.primary[1] == 1.0f);
    CHECK(o.primary[3] == 1.0f);
}

TEST_CASE("lighting: flat shading takes the provoking vertex's lit colour") {
    fixpipe::test::OffscreenContext c(8, 8, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex2f(-1, -1);
    glNormal3f(0, 0, 1); glVertex2f(1, -1);
    glNormal3f(0, 0.6f, 0.8f); glVertex2f(-1, 1);  // the third vertex: n.L = 0.8 for all pixels
    glEnd();
    CHECK(c.at(1, 1)[0] == 163);  // round(0.8 * 0.8 * 255) = round(163.2)
    CHECK(c.at(2, 3)[0] == 163);
}

TEST_CASE("lighting: errors and integer queries, as Mesa reports them") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLfloat f[4] = {0, 0, 0, 0};
    GLint i[4] = {0, 0, 0, 0};
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glLightf(GL_LIGHT0, GL_SHININESS, 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -0.5f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    CHECK(glGetError() == GL_NO_ERROR);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -0.001f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, f);
    CHECK(f[0] == 0.0f);  // unchanged
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glMaterialf(GL_LEFT, GL_SHININESS, 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, GL_POSITION, f);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, f);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glLightModeli(GL_AMBIENT, 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glColorMaterial(GL_LEFT, GL_DIFFUSE);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glEnable(GL_LIGHT0 + 8);
    CHECK(glGetError() == GL_INVALID_ENUM);
    // Only glMaterial is allowed between glBegin and glEnd.
    glBegin(GL_TRIANGLES);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glMaterialf(GL_FRONT, GL_SHININESS, 200);
    glEnd();
    CHECK(glGetError() == GL_INVALID_VALUE);
    // Integer forms: colours map [-1, 1] linearly (Mesa truncates on the way out), other light
    // parameters are truncated and the material shininess is rounded.
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 10.6f);
    glGetLightiv(GL_LIGHT2, GL_SPOT_EXPONENT, i);
    CHECK(i[0] == 10);
    const GLfloat p[4] = {1.6f, -2.5f, 3.5f, 1};
    glLightfv(GL_LIGHT2, GL_POSITION, p);
    glGetLightiv(GL_LIGHT2, GL_POSITION, i);
    CHECK(i[0] == 1); CHECK(i[1] == -2); CHECK(i[2] == 3); CHECK(i[3] == 1);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, i);
    CHECK(i[0] == 2147483647);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.6f);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, i);
    CHECK(i[0] == 13);
    const GLint iv[4] = {5, 6, 7, 8};
    glLightiv(GL_LIGHT1, GL_DIFFUSE, iv);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, f);
    CHECK(f[0] == doctest::Approx(11.0 / 4294967295.0));
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, i);
    CHECK(i[0] == 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, i);
    CHECK(i[0] == GL_SEPARATE_SPECULAR_COLOR);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, i);
    CHECK(i[0] == GL_BACK);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, i);
    CHECK(i[0] == GL_SPECULAR);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("lighting: zero shininess, Mesa's two forms of the specular factor") {
    // n.L > 0 but n.h < 0: a grazing light from +x, and a local viewer far out at -x below the
    // surface's horizon as seen from the vertex. With shininess 0 the spec's factor is 0^0 = 1;
    // Mesa gives 1 when every lit face has shininess 0 (its shortcut), and pow(max(n.h, 0), 0) = 0
    // when the other face of a two-sided setup has a non-zero shininess. Both checked against Mesa.
    fixpipe::test::OffscreenContext c(4, 4);
    setup_light0(d4(1, 0, 0.1f, 0), d4(0, 0, 0, 1), d4(0, 0, 0, 1), d4(1, 1, 1, 1));
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    glMaterialf(GL_BACK, GL_SHININESS, 20);
    CHECK(run_one({5, 0, 1, 1}, {0, 0, 1}).primary[0] == 0.5f);  // one-sided: the back does not count
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    CHECK(run_one({5, 0, 1, 1}, {0, 0, 1}).primary[0] == 0.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 0);
    CHECK(run_one({5, 0, 1, 1}, {0, 0, 1}).primary[0] == 0.5f);
}

TEST_CASE("lighting: the setting commands compile into display lists, the queries do not") {
    fixpipe::test::OffscreenContext c(4, 4);
    GLfloat v[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    glNewList(1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_BACK, GL_EMISSION);
    glEndList();
    v[0] = 0.9f;  // the list keeps its own copy of the array
    GLfloat got[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    CHECK(got[0] == 0.8f);  // GL_COMPILE: not executed
    glCallList(1);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    CHECK(got[0] == 0.5f);
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, got);
    CHECK(got[0] == 45.0f);
    GLint i = 0;
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &i);
    CHECK(i == 1);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &i);
    CHECK(i == GL_BACK);
    CHECK(glGetError() == GL_NO_ERROR);
}
