// Raster position and pixel rectangles (issue 6): glDrawPixels placement, formats, zoom and
// transfer; glBitmap placement and moves; glCopyPixels; pixel maps; state and errors.
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <cstdint>

#include "test_support.hpp"

namespace {

using fixpipe::test::pixel_ortho;

}  // namespace

TEST_CASE("pixel rectangles: glDrawPixels at the rounded raster position, with zoom and transfer") {
    fixpipe::test::OffscreenContext off(16, 16, 24);
    REQUIRE(off.ctx);
    pixel_ortho(16, 16);
    const GLubyte img[2 * 2 * 4] = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255};
    glRasterPos2f(2.4f, 3.6f);  // rounds to (2, 4)
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK(off.at(2, 4)[0] == 10);
    CHECK(off.at(3, 4)[1] == 50);
    CHECK(off.at(2, 5)[2] == 90);
    CHECK(off.at(3, 5)[0] == 100);
    CHECK(off.at(1, 4)[3] == 0);  // nothing outside the rectangle
    CHECK(off.at(4, 4)[3] == 0);
    // Zoom 2 x 3: every source pixel covers a 2x3 block.
    glPixelZoom(2.0f, 3.0f);
    glRasterPos2i(8, 0);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    for (int y = 0; y < 6; ++y)
        for (int x = 8; x < 12; ++x) {
            const int src = (y / 3) * 2 + (x - 8) / 2;
            CHECK_MESSAGE(off.at(x, y)[0] == img[src * 4], x << "," << y);
        }
    glPixelZoom(1.0f, 1.0f);
    // Luminance with red scale 0.5 and green bias 0.25: 200/255 * 0.5 = 100/255.
    const GLubyte lum = 200;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glRasterPos2i(0, 12);
    glDrawPixels(1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &lum);
    CHECK(off.at(0, 12)[0] == 100);
    CHECK(off.at(0, 12)[1] == 255);  // 200/255 + 0.25 clamps to 1
    CHECK(off.at(0, 12)[2] == 200);
    CHECK(off.at(0, 12)[3] == 255);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    GLfloat f = 0;
    glGetFloatv(GL_RED_SCALE, &f);
    CHECK(f == 1.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP + 1, &lum);
    CHECK(glGetError() == GL_INVALID_ENUM);
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &lum);
    CHECK(glGetError() == GL_INVALID_VALUE);
}

TEST_CASE("pixel rectangles: an invalid raster position draws nothing") {
    fixpipe::test::OffscreenContext off(4, 4, 0);
    REQUIRE(off.ctx);
    pixel_ortho(4, 4);
    glRasterPos2f(-1.0f, 1.0f);  // outside the view volume
    GLboolean valid = GL_TRUE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid == GL_FALSE);
    const GLubyte px[4] = {255, 255, 255, 255};
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) CHECK(off.at(x, y)[3] == 0);
    glWindowPos2i(1, 2);  // window positions are always valid
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid == GL_TRUE);
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(rp[0] == 1.0f);
    CHECK(rp[1] == 2.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(off.at(1, 2)[0] == 255);
}

TEST_CASE("pixel rectangles: glBitmap places bits at floor(raster + 1e-4 - origin) and moves") {
    fixpipe::test::OffscreenContext off(16, 4, 0);
    REQUIRE(off.ctx);
    pixel_ortho(16, 4);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRasterPos2f(2.99995f, 1.0f);  // + 1e-4 floors to 3
    glColor3f(0.0f, 1.0f, 0.0f);   // the raster colour was latched at glRasterPos
    const GLubyte bits[4] = {0xA0, 0, 0, 0};  // row 0: pixels 0 and 2 (MSB first); row 1 empty
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(3, 2, 0.0f, 0.0f, 5.0f, 0.0f, bits);
    glBitmap(3, 2, 0.0f, 0.0f, 5.0f, 0.0f, bits);
    const bool expect[16] = {0, 0, 0, 1, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0};
    for (int x = 0; x < 16; ++x) {
        CHECK_MESSAGE((off.at(x, 1)[3] != 0) == expect[x], "x = " << x);
        if (expect[x]) CHECK(off.at(x, 1)[0] == 255);
    }
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(rp[0] == doctest::Approx(12.99995f));
}

TEST_CASE("pixel rectangles: glCopyPixels copies colour, stencil; pixel maps") {
    fixpipe::test::OffscreenContext off(8, 8, 24, 8);
    REQUIRE(off.ctx);
    pixel_ortho(8, 8);
    glColor3f(0.2f, 0.4f, 0.6f);
    glRectf(0, 0, 2, 2);
    glRasterPos2i(5, 5);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    CHECK(off.at(5, 5)[0] == 51);
    CHECK(off.at(6, 6)[2] == 153);
    CHECK(off.at(4, 5)[3] == 0);
    // Colour maps: R_TO_R inverts red.
    const GLfloat inv[2] = {1.0f, 0.0f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, inv);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glRasterPos2i(0, 5);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);  // red 0.2 -> index round(0.2) = 0 -> 1.0
    CHECK(off.at(0, 5)[0] == 255);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    GLint size = 0;
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
    CHECK(size == 2);
    GLfloat back[2];
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
    CHECK(back[0] == 1.0f);
    CHECK(back[1] == 0.0f);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, inv);  // index maps need a power-of-two size
    CHECK(glGetError() == GL_INVALID_VALUE);
    // Stencil indices go straight to the stencil buffer.
    const GLubyte s[1] = {7};
    glRasterPos2i(3, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 7, 0xFF);
    glColor3f(1, 1, 1);
    glRectf(0, 0, 8, 8);
    CHECK(off.at(3, 3)[1] == 255);
    CHECK(off.at(2, 3)[1] != 255);
    glCopyPixels(0, 0, 1, 1, GL_COLOR + 7);
    CHECK(glGetError() == GL_INVALID_ENUM);
}
