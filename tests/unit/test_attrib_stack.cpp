// glPushAttrib/glPopAttrib restore exactly the groups they name; client stacks likewise.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include "test_support.hpp"

TEST_CASE("attribute stack: groups are restored, others left alone") {
    fixpipe::test::OffscreenContext c(8, 8);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glShadeModel(GL_FLAT);
    glLineWidth(3);
    glViewport(1, 2, 3, 4);
    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_VIEWPORT_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);  // GL_LIGHTING_BIT: not saved
    glLineWidth(5);           // GL_LINE_BIT: not saved
    glViewport(0, 0, 8, 8);
    glPopAttrib();
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
    GLint v[4];
    glGetIntegerv(GL_DEPTH_FUNC, v);
    CHECK(v[0] == GL_GREATER);
    glGetIntegerv(GL_SHADE_MODEL, v);
    CHECK(v[0] == GL_SMOOTH);
    float w = 0;
    glGetFloatv(GL_LINE_WIDTH, &w);
    CHECK(w == 5.0f);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[0] == 1);
    CHECK(v[3] == 4);

    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glPopAttrib();
    CHECK(glIsEnabled(GL_BLEND) == GL_FALSE);
    CHECK(glIsEnabled(GL_CULL_FACE) == GL_FALSE);
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);

    glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
    glColor3f(0.25f, 0.5f, 1);
    glClearColor(1, 1, 1, 1);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPopAttrib();
    float col[4];
    glGetFloatv(GL_CURRENT_COLOR, col);
    CHECK(col[0] == 1.0f);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, col);
    CHECK(col[0] == 0.0f);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    CHECK(mask[0] == GL_TRUE);
}

TEST_CASE("attribute stack: depth limits and client attributes") {
    fixpipe::test::OffscreenContext c(8, 8);
    glPopAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW);
    for (int i = 0; i < 16; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK(glGetError() == GL_NO_ERROR);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK(glGetError() == GL_STACK_OVERFLOW);
    for (int i = 0; i < 16; ++i) glPopAttrib();
    CHECK(glGetError() == GL_NO_ERROR);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    GLint a = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &a);
    CHECK(a == 2);
    CHECK(glIsEnabled(GL_VERTEX_ARRAY) == GL_TRUE);
    glPopClientAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW);
}

TEST_CASE("attribute stack: GL_EVAL_BIT restores map enables, GL_AUTO_NORMAL and the grid") {
    fixpipe::test::OffscreenContext c(8, 8);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid1f(7, 0.0f, 2.0f);
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(3, 1.0f, 5.0f);
    glPopAttrib();
    CHECK(glIsEnabled(GL_MAP2_VERTEX_3) == GL_TRUE);
    CHECK(glIsEnabled(GL_AUTO_NORMAL) == GL_FALSE);
    GLint n = 0;
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &n);
    CHECK(n == 7);
}

TEST_CASE("evaluators: glMapGrid1 and glMapGrid2 keep separate grids; GL_COLOR_SUM adds the secondary colour") {
    fixpipe::test::OffscreenContext c(8, 8);
    glMapGrid1f(5, 0.0f, 1.0f);
    glMapGrid2f(9, 2.0f, 3.0f, 4, 0.0f, 1.0f);
    GLint n[2] = {0, 0};
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, n);
    CHECK(n[0] == 5);
    float d[2];
    glGetFloatv(GL_MAP1_GRID_DOMAIN, d);
    CHECK(d[1] == 1.0f);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, n);
    CHECK(n[0] == 9);
    CHECK(n[1] == 4);
    // Colour sum (values checked against Mesa: 0.25 + 0.5 -> 191, 0 + 0.25 -> 64).
    glEnable(GL_COLOR_SUM);
    glColor3f(0.25f, 0.0f, 0.5f);
    glSecondaryColor3f(0.5f, 0.25f, 0.75f);
    glRectf(-1, -1, 1, 1);
    CHECK(c.at(4, 4)[0] == 191);
    CHECK(c.at(4, 4)[1] == 64);
    CHECK(c.at(4, 4)[2] == 255);
}
