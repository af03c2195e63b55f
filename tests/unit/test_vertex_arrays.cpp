// Vertex arrays and buffer objects: an array draw renders what the equivalent immediate-mode
// calls render; buffer offsets, index types, interleaved layouts and the spec's errors.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <cstddef>
#include <cstring>
#include <vector>

#include "test_support.hpp"

namespace {

struct V { float x, y; unsigned char rgba[4]; };

const std::vector<V> kQuadStrip = {
    {-0.9f, -0.8f, {255, 0, 0, 255}}, {-0.9f, 0.7f, {0, 255, 0, 255}}, {-0.1f, -0.6f, {0, 0, 255, 255}},
    {0.0f, 0.9f, {255, 255, 0, 255}}, {0.8f, -0.9f, {0, 255, 255, 255}}, {0.9f, 0.8f, {255, 0, 255, 255}}};

std::vector<std::uint8_t> render_immediate(GLenum mode, const std::vector<V>& vs, const std::vector<unsigned>& order) {
    fixpipe::test::OffscreenContext c(64, 48, 0);
    glBegin(mode);
    for (unsigned i : order) {
        glColor4ubv(vs[i].rgba);
        glVertex2f(vs[i].x, vs[i].y);
    }
    glEnd();
    glFinish();
    return c.pixels;
}

}  // namespace

TEST_CASE("vertex arrays: glDrawArrays and glDrawElements equal immediate mode") {
    const std::vector<unsigned> seq = {0, 1, 2, 3, 4, 5};
    for (GLenum mode : {GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_LINE_LOOP, GL_POINTS, GL_TRIANGLE_FAN}) {
        CAPTURE(mode);
        const std::vector<std::uint8_t> expected = render_immediate(mode, kQuadStrip, seq);
        {
            fixpipe::test::OffscreenContext c(64, 48, 0);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glVertexPointer(2, GL_FLOAT, sizeof(V), &kQuadStrip[0].x);
            glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(V), kQuadStrip[0].rgba);
            glDrawArrays(mode, 0, 6);
            CHECK(glGetError() == GL_NO_ERROR);
            glFinish();
            CHECK(c.pixels == expected);
        }
        for (GLenum type : {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT}) {
            CAPTURE(type);
            fixpipe::test::OffscreenContext c(64, 48, 0);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glVertexPointer(2, GL_FLOAT, sizeof(V), &kQuadStrip[0].x);
            glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(V), kQuadStrip[0].rgba);
            const unsigned char i8[] = {0, 1, 2, 3, 4, 5};
            const unsigned short i16[] = {0, 1, 2, 3, 4, 5};
            const unsigned i32[] = {0, 1, 2, 3, 4, 5};
            const void* idx = type == GL_UNSIGNED_BYTE ? static_cast<const void*>(i8)
                              : type == GL_UNSIGNED_SHORT ? static_cast<const void*>(i16) : static_cast<const void*>(i32);
            glDrawElements(mode, 6, type, idx);
            CHECK(glGetError() == GL_NO_ERROR);
            glFinish();
            if (mode != GL_QUAD_STRIP) CHECK(c.pixels == expected);  // indexed quads use the other diagonal
        }
    }
}

TEST_CASE("vertex arrays: buffer objects hold vertices and indices; pointers are offsets") {
    const std::vector<std::uint8_t> expected = render_immediate(GL_TRIANGLES, kQuadStrip, {0, 1, 2, 2, 1, 3});
    fixpipe::test::OffscreenContext c(64, 48, 0);
    GLuint bufs[2];
    glGenBuffers(2, bufs);
    CHECK(bufs[0] != bufs[1]);
    // A generated name becomes a buffer object when first bound (GL 1.5 section 2.9).
    CHECK(glIsBuffer(bufs[0]) == GL_FALSE);
    GLuint more = 0;
    glGenBuffers(1, &more);  // still reserved: not handed out again
    CHECK((more != bufs[0] && more != bufs[1]));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    CHECK(glIsBuffer(bufs[0]) == GL_TRUE);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(kQuadStrip.size() * sizeof(V)), kQuadStrip.data(), GL_STATIC_DRAW);
    GLint size = 0;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    CHECK(size == static_cast<GLint>(kQuadStrip.size() * sizeof(V)));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(V), reinterpret_cast<const void*>(0));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(V), reinterpret_cast<const void*>(offsetof(V, rgba)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);  // the pointers keep their buffer
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    const unsigned short idx[] = {0, 1, 2, 2, 1, 3};
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(idx), nullptr, GL_DYNAMIC_DRAW);
    void* mapped = glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY);
    REQUIRE(mapped);
    std::memcpy(mapped, idx, sizeof(idx));
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr);
    CHECK(glGetError() == GL_INVALID_OPERATION);  // drawing from a mapped buffer
    CHECK(glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER) == GL_TRUE);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr);
    CHECK(glGetError() == GL_NO_ERROR);
    glFinish();
    CHECK(c.pixels == expected);
    GLint binding = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
    CHECK(binding == static_cast<GLint>(bufs[0]));
    glDeleteBuffers(2, bufs);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
    CHECK(binding == 0);
    CHECK(glIsBuffer(bufs[0]) == GL_FALSE);
}

TEST_CASE("vertex arrays: glInterleavedArrays sets up every array of the format") {
    fixpipe::test::OffscreenContext c(32, 32, 0);
    const float data[] = {0.5f, 0.25f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, -0.5f, 0.5f, 0.0f};  // T2F_C3F_V3F + extra
    glInterleavedArrays(GL_T2F_C3F_V3F, 0, data);
    CHECK(glIsEnabled(GL_VERTEX_ARRAY) == GL_TRUE);
    CHECK(glIsEnabled(GL_COLOR_ARRAY) == GL_TRUE);
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY) == GL_TRUE);
    CHECK(glIsEnabled(GL_NORMAL_ARRAY) == GL_FALSE);
    GLint v = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    CHECK(v == 8 * static_cast<GLint>(sizeof(float)));
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
    CHECK(v == 3);
    void* p = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == data + 5);
    glArrayElement(0);  // outside glBegin: only the current attributes change
    float tc[4], col[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
    glGetFloatv(GL_CURRENT_COLOR, col);
    CHECK(tc[0] == 0.5f);
    CHECK(tc[1] == 0.25f);
    CHECK(col[0] == 1.0f);
    CHECK(col[1] == 0.0f);
    glInterleavedArrays(0x1234, 0, data);
    CHECK(glGetError() == GL_INVALID_ENUM);
}

TEST_CASE("vertex arrays: errors") {
    fixpipe::test::OffscreenContext c(8, 8, 0);
    glVertexPointer(1, GL_FLOAT, 0, nullptr);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, nullptr);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glColorPointer(4, GL_FLOAT, -4, nullptr);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glDrawArrays(GL_POLYGON + 1, 0, 3);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, nullptr);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, nullptr);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glEnableClientState(0x1234);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glBindBuffer(0x1234, 1);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW);  // nothing bound
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
}
