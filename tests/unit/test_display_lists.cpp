// Display lists: compiled commands replay to the same pixels and state as immediate execution;
// COMPILE does not execute, COMPILE_AND_EXECUTE does; nesting, glCallLists types, errors.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <vector>

#include "test_support.hpp"

namespace {

void scene() {
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glRotatef(20, 0, 0, 1);
    glScalef(0.8f, 0.8f, 1);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glColor3ub(0, 255, 0);
    glVertex2f(1, -1);
    glColor3f(0, 0, 1);
    glVertex2f(0, 1);
    glEnd();
    glPopMatrix();
    glRectf(0.5f, 0.5f, 0.9f, 0.9f);
}

}  // namespace

TEST_CASE("display lists: a compiled list replays to the same image; GL_COMPILE does not execute") {
    fixpipe::test::OffscreenContext direct(48, 48, 0), listed(48, 48, 0);
    OSMesaMakeCurrent(direct.ctx, direct.pixels.data(), GL_UNSIGNED_BYTE, 48, 48);
    scene();
    OSMesaMakeCurrent(listed.ctx, listed.pixels.data(), GL_UNSIGNED_BYTE, 48, 48);
    const GLuint list = glGenLists(1);
    REQUIRE(list != 0);
    CHECK(glIsList(list) == GL_TRUE);
    glNewList(list, GL_COMPILE);
    GLint v = 0;
    glGetIntegerv(GL_LIST_INDEX, &v);
    CHECK(v == static_cast<GLint>(list));
    glGetIntegerv(GL_LIST_MODE, &v);
    CHECK(v == GL_COMPILE);
    scene();
    glEndList();
    glFinish();
    for (std::uint8_t b : listed.pixels) REQUIRE(b == 0);  // nothing drawn while compiling
    GLint depth = 0;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    CHECK(depth == 1);
    glCallList(list);
    glFinish();
    CHECK(listed.pixels == direct.pixels);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("display lists: COMPILE_AND_EXECUTE, nesting, glCallLists with a base") {
    fixpipe::test::OffscreenContext c(16, 16, 0);
    const GLuint base = glGenLists(3);
    glNewList(base, GL_COMPILE_AND_EXECUTE);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEndList();
    CHECK(c.at(0, 0)[0] == 255);  // executed while compiling
    glNewList(base + 1, GL_COMPILE);
    glClearColor(0, 1, 0, 1);
    glEndList();
    glNewList(base + 2, GL_COMPILE);  // nested call: the list refers to base+1 by name
    glCallList(base + 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEndList();
    glCallList(base + 2);
    CHECK(c.at(0, 0)[1] == 255);
    CHECK(c.at(0, 0)[0] == 0);
    // glCallLists adds the list base to each name.
    glListBase(base);
    const GLubyte names[] = {0};
    glCallLists(1, GL_UNSIGNED_BYTE, names);
    CHECK(c.at(0, 0)[0] == 255);
    const GLubyte two[] = {0, 2};  // GL_2_BYTES: (0 * 256 + 2)
    glCallLists(1, GL_2_BYTES, two);
    CHECK(c.at(0, 0)[1] == 255);
    // A list that calls itself stops at the nesting limit instead of recursing forever.
    glListBase(0);
    const GLuint self = glGenLists(1);
    glNewList(self, GL_COMPILE);
    glCallList(self);
    glEndList();
    glCallList(self);
    CHECK(glGetError() == GL_NO_ERROR);
    glDeleteLists(base, 3);
    CHECK(glIsList(base) == GL_FALSE);
}

TEST_CASE("display lists: errors") {
    fixpipe::test::OffscreenContext c(8, 8, 0);
    glNewList(0, GL_COMPILE);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glNewList(1, GL_FLOAT);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glEndList();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glEndList();
    CHECK(glGenLists(-1) == 0u);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glCallLists(1, GL_DOUBLE, nullptr);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("display lists: texture images, parameters and fragment state are compiled with copies of their data") {
    fixpipe::test::OffscreenContext direct(32, 32, 0), listed(32, 32, 0);
    auto scene = [](const GLubyte* texels) {
        GLuint tex = 0;
        glGenTextures(1, &tex);  // not compiled: executes immediately
        glBindTexture(GL_TEXTURE_2D, tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(1, 0.5f, 0.25f, 0.5f);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(-1, -1);
        glTexCoord2f(1, 0); glVertex2f(1, -1);
        glTexCoord2f(1, 1); glVertex2f(1, 1);
        glTexCoord2f(0, 1); glVertex2f(-1, 1);
        glEnd();
    };
    GLubyte texels[4] = {255, 64, 128, 0};
    OSMesaMakeCurrent(direct.ctx, direct.pixels.data(), GL_UNSIGNED_BYTE, 32, 32);
    scene(texels);
    OSMesaMakeCurrent(listed.ctx, listed.pixels.data(), GL_UNSIGNED_BYTE, 32, 32);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    scene(texels);
    glEndList();
    texels[0] = texels[1] = texels[2] = texels[3] = 7;  // the list holds its own copy
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);             // and the unpack state it was compiled under
    glCallList(list);
    glFinish();
    CHECK(listed.pixels == direct.pixels);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("display lists: glMap2 is compiled with a copy of its control points") {
    fixpipe::test::OffscreenContext direct(24, 24, 0), listed(24, 24, 0);
    GLfloat patch[2][2][3] = {{{-0.8f, -0.8f, 0}, {0.8f, -0.8f, 0}}, {{-0.8f, 0.8f, 0}, {0.8f, 0.8f, 0}}};
    auto draw = [&] {
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &patch[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        glMapGrid2f(4, 0, 1, 4, 0, 1);
        glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    };
    OSMesaMakeCurrent(direct.ctx, direct.pixels.data(), GL_UNSIGNED_BYTE, 24, 24);
    draw();
    OSMesaMakeCurrent(listed.ctx, listed.pixels.data(), GL_UNSIGNED_BYTE, 24, 24);
    glNewList(1, GL_COMPILE);
    draw();
    glEndList();
    patch[0][0][0] = 5.0f;  // changing the array afterwards must not change the list
    glCallList(1);
    glFinish();
    CHECK(listed.pixels == direct.pixels);
    int lit = 0;
    for (std::size_t i = 3; i < listed.pixels.size(); i += 4) lit += listed.pixels[i] != 0;
    CHECK(lit > 100);
}
