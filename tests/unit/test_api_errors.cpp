// GL errors as the specification names them, the rule that a failing call changes no state, and
// harmless calls without a current context.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include "test_support.hpp"

TEST_CASE("errors: bad enums are GL_INVALID_ENUM and change nothing") {
    fixpipe::test::OffscreenContext c(8, 8);
    glEnable(0x1234);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glMatrixMode(GL_PROJECTION);
    glMatrixMode(0x1234);
    CHECK(glGetError() == GL_INVALID_ENUM);
    GLint v = 0;
    glGetIntegerv(GL_MATRIX_MODE, &v);
    CHECK(v == GL_PROJECTION);
    glDepthFunc(GL_GREATER);
    glDepthFunc(GL_NEVER - 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    CHECK(v == GL_GREATER);
    glShadeModel(GL_FLAT);
    glShadeModel(GL_FRONT);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glGetIntegerv(GL_SHADE_MODEL, &v);
    CHECK(v == GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POLYGON);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glPolygonMode(GL_LINE, GL_LINE);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glFrontFace(GL_FRONT);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glCullFace(GL_CCW);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glBegin(GL_POLYGON + 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glHint(GL_FOG_HINT, GL_FRONT);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glHint(0x1234, GL_NICEST);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glGetIntegerv(0x1234, &v);
    CHECK(glGetError() == GL_INVALID_ENUM);
    CHECK(glGetString(0x1234) == nullptr);
    CHECK(glGetError() == GL_INVALID_ENUM);
    CHECK(glIsEnabled(0x1234) == GL_FALSE);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("errors: bad values are GL_INVALID_VALUE and change nothing") {
    fixpipe::test::OffscreenContext c(8, 8);
    GLint vp[4];
    glViewport(1, 2, 3, 4);
    glViewport(0, 0, -1, 4);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == 3);
    glScissor(0, 0, 4, -4);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glPointSize(0.0f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glLineWidth(-1.0f);
    CHECK(glGetError() == GL_INVALID_VALUE);
    GLfloat f = 0;
    glGetFloatv(GL_LINE_WIDTH, &f);
    CHECK(f == 1.0f);
    glClear(0x00000001);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, -1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8 + 0x1000, nullptr);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("errors: glBegin/glEnd misuse is GL_INVALID_OPERATION") {
    fixpipe::test::OffscreenContext c(8, 8);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);      // nested
    glMatrixMode(GL_PROJECTION);  // not allowed inside
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    CHECK(glGetError() == GL_NO_ERROR);  // not allowed inside either: returns 0, records the error
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);  // the first error recorded inside is kept
    CHECK(glGetError() == GL_NO_ERROR);
    GLint v = 0;
    glGetIntegerv(GL_MATRIX_MODE, &v);
    CHECK(v == GL_MODELVIEW);
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
}

TEST_CASE("errors: only the first error is kept until glGetError reads it") {
    fixpipe::test::OffscreenContext c(8, 8);
    glEnable(0x1234);
    glLineWidth(-1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("no context: every call is a harmless no-op") {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    REQUIRE(OSMesaGetCurrentContext() == nullptr);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glEnd();
    glClear(GL_COLOR_BUFFER_BIT);
    GLint v = 42;
    glGetIntegerv(GL_VIEWPORT, &v);
    CHECK(v == 42);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_VERSION) == nullptr);
    unsigned char buf[4] = {1, 2, 3, 4};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    CHECK(buf[0] == 1);
}

TEST_CASE("OSMesa: make-current validation, first binding sets viewport and scissor") {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    REQUIRE(ctx);
    unsigned char small[4 * 4 * 4], big[10 * 6 * 4];
    CHECK(OSMesaMakeCurrent(ctx, nullptr, GL_UNSIGNED_BYTE, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_FLOAT, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 0, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 20000, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, 4) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == ctx);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == 4);
    CHECK(vp[3] == 4);
    GLint bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK(bits == 16);
    // Rebinding another size keeps the viewport (only the first binding sets it) but resizes the
    // buffers.
    CHECK(OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, 10, 6) == GL_TRUE);
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == 4);
    GLint w = 0, h = 0, bpv = 0;
    void* depth = nullptr;
    CHECK(OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth) == GL_TRUE);
    CHECK(w == 10);
    CHECK(h == 6);
    CHECK(bpv == 2);
    CHECK(reinterpret_cast<void*>(OSMesaGetProcAddress("glBegin")) == reinterpret_cast<void*>(&glBegin));
    CHECK(!OSMesaGetProcAddress("glNoSuchFunction"));
    CHECK(!OSMesaGetProcAddress("strlen"));
    OSMesaDestroyContext(ctx);
    CHECK(OSMesaGetCurrentContext() == nullptr);
    CHECK(OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 0, nullptr) == nullptr);
}
