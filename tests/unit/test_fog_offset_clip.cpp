// Fog factors, polygon offset values and user clip planes (issue 6).
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "fragment/fog.hpp"
#include "raster/polygon_offset.hpp"
#include "state/context.hpp"
#include "test_support.hpp"

using namespace fixpipe;

namespace {

using fixpipe::test::pixel_ortho;

PipelineVertex window_vertex(float x, float y, float z) {
    PipelineVertex v{};
    v.window[0] = x;
    v.window[1] = y;
    v.window[2] = z;
    v.window[3] = 1.0f;
    return v;
}

}  // namespace

TEST_CASE("fog: factors of the three modes") {
    FogState st;
    st.mode = FogMode::Linear;
    st.start = 2.0f;
    st.end = 10.0f;
    FogParams p = make_fog_params(st);
    CHECK(fog_factor(p, 2.0f) == 1.0f);
    CHECK(fog_factor(p, 10.0f) == 0.0f);
    CHECK(fog_factor(p, 6.0f) == 0.5f);
    CHECK(fog_factor(p, 0.0f) == 1.0f);   // clamped
    CHECK(fog_factor(p, 50.0f) == 0.0f);  // clamped
    st.mode = FogMode::Exp;
    st.density = 0.35f;
    p = make_fog_params(st);
    // exp2(-c * d / ln 2) is exp(-d c) up to float rounding of the rescaled argument: a few ulp.
    for (float c : {0.0f, 0.5f, 1.0f, 3.0f, 7.5f})
        CHECK(fog_factor(p, c) == doctest::Approx(std::exp(-0.35 * c)).epsilon(1e-6));
    st.mode = FogMode::Exp2;
    p = make_fog_params(st);
    for (float c : {0.0f, 0.5f, 1.0f, 3.0f, 7.5f})
        CHECK(fog_factor(p, c) == doctest::Approx(std::exp(-(0.35 * c) * (0.35 * c))).epsilon(1e-6));
    CHECK(fog_factor(p, 0.0f) == 1.0f);
}

TEST_CASE("fog: per-fragment blend towards the fog colour through the API") {
    test::OffscreenContext off(2, 1, 24);
    REQUIRE(off.ctx);
    pixel_ortho(2, 1);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    const GLfloat fog_colour[4] = {0.0f, 1.0f, 0.2f, 0.0f};
    glFogfv(GL_FOG_COLOR, fog_colour);
    glBegin(GL_POINTS);
    glColor4f(1, 0, 0, 1);
    glVertex3f(0.5f, 0.5f, -0.5f);  // eye z -0.5: fog coordinate 0.5, f = 0.5
    glVertex3f(1.5f, 0.5f, 0.25f);  // |eye z| = 0.25: f = 0.75
    glEnd();
    const std::uint8_t* p = off.at(0, 0);
    CHECK(p[0] == 128);  // 0.5 * 255 = 127.5 rounds to even
    CHECK(p[1] == 128);
    CHECK(p[2] == 26);   // 0.5 * 0.2 * 255 = 25.5 -> 26
    CHECK(p[3] == 255);  // alpha is not fogged
    p = off.at(1, 0);
    CHECK(p[0] == 191);  // 0.75 * 255 = 191.25
    CHECK(p[1] == 64);   // 0.25 * 255 = 63.75
    GLint mode = 0;
    glGetIntegerv(GL_FOG_MODE, &mode);
    CHECK(mode == GL_LINEAR);
    glFogi(GL_FOG_MODE, GL_LINE);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glFogf(GL_FOG_DENSITY, -1.0f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glFogf(GL_FOG_COLOR, 1.0f);  // a vector parameter through the scalar call
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("polygon offset: units are 2 * mrd, factor scales the larger slope") {
    PolygonOffsetConfig off;
    off.fill = true;
    off.mrd = static_cast<float>(1.0 / 16777215.0);
    off.units = 1.0f;
    const PipelineVertex a = window_vertex(0, 0, 0.5f), b = window_vertex(64, 0, 0.5f), c = window_vertex(0, 64, 0.5f);
    CHECK(raster::fill_offset(a, b, c, off) == static_cast<float>(2.0 / 16777215.0));
    // z rising 1/64 per pixel in x, 1/128 per pixel in y: max slope 1/64.
    off.units = 0.0f;
    off.factor = 2.0f;
    const PipelineVertex d = window_vertex(0, 0, 0.0f), e = window_vertex(64, 0, 1.0f), f = window_vertex(0, 128, 1.0f);
    CHECK(raster::fill_offset(d, e, f, off) == doctest::Approx(2.0 / 64.0).epsilon(1e-6));
    CHECK(raster::unfilled_offset(d, e, f, off) == doctest::Approx(2.0 / 64.0).epsilon(1e-6));
    // Negative slopes count by magnitude; a clockwise triangle gives the same offset.
    CHECK(raster::fill_offset(e, d, f, off) == doctest::Approx(2.0 / 64.0).epsilon(1e-6));
}

TEST_CASE("polygon offset: depth values written through the API") {
    test::OffscreenContext off(8, 8, 24);
    REQUIRE(off.ctx);
    pixel_ortho(8, 8);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 3.0f);
    glRectf(0, 0, 8, 8);  // window z 0.5
    glFinish();  // rendering is deferred until pixels are observable
    const DepthBuffer& db = current_context()->framebuffer.depth;
    const float z = 0.5f + static_cast<float>(3.0 * 2.0 / 16777215.0);
    CHECK(db.get(3, 3) == static_cast<std::uint32_t>(std::nearbyint(z * 16777215.0f)));
    CHECK(db.get(3, 3) == 8388613u);  // not 8388608 + 6: the sum is rounded to float before quantizing
    // Offset pushes past the far plane: clamped to 1.
    glPolygonOffset(0.0f, 1e8f);
    glRectf(0, 0, 8, 8);
    glFinish();
    CHECK(db.get(1, 1) == 0xFFFFFFu);
    // Disabled for fill: no offset.
    glDisable(GL_POLYGON_OFFSET_FILL);
    glRectf(0, 0, 8, 8);
    glFinish();
    CHECK(db.get(1, 1) == 8388608u);
    GLfloat units = 0;
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    CHECK(units == 1e8f);
}

TEST_CASE("user clip planes: eye-space plane, transformed at glClipPlane time") {
    test::OffscreenContext off(8, 2, 0);
    REQUIRE(off.ctx);
    pixel_ortho(8, 2);
    glTranslatef(2, 0, 0);
    const GLdouble eq[4] = {1, 0, 0, -4};  // x_object >= 4, i.e. x_eye >= 6
    glClipPlane(GL_CLIP_PLANE0, eq);
    GLdouble got[4];
    glGetClipPlane(GL_CLIP_PLANE0, got);
    CHECK(got[0] == 1.0);
    CHECK(got[3] == -6.0);
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE0);
    CHECK(glIsEnabled(GL_CLIP_PLANE0) == GL_TRUE);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRectf(0, 0, 8, 2);
    for (int x = 0; x < 8; ++x) CHECK_MESSAGE(off.at(x, 0)[0] == (x >= 6 ? 255 : 0), "x = " << x);
    // Lines and points are clipped too.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex2f(0.0f, 1.5f);
    glVertex2f(8.0f, 1.5f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(1.5f, 0.5f);
    glVertex2f(6.5f, 0.5f);
    glEnd();
    CHECK(off.at(3, 1)[0] == 0);
    CHECK(off.at(6, 1)[0] == 255);
    CHECK(off.at(1, 0)[0] == 0);
    CHECK(off.at(6, 0)[0] == 255);
    glClipPlane(GL_CLIP_PLANE0 + 8, eq);
    CHECK(glGetError() == GL_INVALID_ENUM);
}
