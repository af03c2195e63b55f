/*
 * api_end_to_end: an OSMesa context from creation to pixels in the caller's buffer.
 *
 * A 64x48 buffer is cleared to a known colour and an axis-aligned rectangle is drawn from two
 * triangles in glOrtho(0, 64, 0, 48) coordinates, its edges on pixel boundaries: x in [16, 40),
 * y in [8, 32). Pixel centres sit at +0.5, so every pixel is unambiguously inside or outside and the
 * whole image is predicted exactly. Checked: the OSMesa queries, every pixel of the caller's buffer
 * (Y_UP on and off, OSMESA_ROW_LENGTH padding, RGBA / BGRA / RGB byte orders), glReadPixels with
 * pack parameters (colour as bytes and floats, depth as floats and uints), OSMesaGetDepthBuffer's
 * bytes per value, and the depth test hiding a farther rectangle.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdlib.h>

#include "api_check.h"

#define W 64
#define H 48
#define PADDED_ROW 80 /* pixels per row for the OSMESA_ROW_LENGTH case */
#define SENTINEL 0xEE /* bytes OSMesa / glReadPixels must not touch */

/* Clear colour 0.2, 0.4, 0.6, 0.8 quantizes to exactly 51, 102, 153, 204 (c * 255 rounded). */
static const unsigned char CLEAR_RGBA[4] = {51, 102, 153, 204};
/* The rectangle is drawn with glColor4ub, which round-trips 8-bit values exactly. */
static const unsigned char RECT_RGBA[4] = {200, 100, 50, 255};

enum { RECT_X0 = 16, RECT_X1 = 40, RECT_Y0 = 8, RECT_Y1 = 32 };

typedef struct {
    int x0, y0, x1, y1; /* half-open pixel rectangle [x0, x1) x [y0, y1), GL window coordinates */
    unsigned char rgba[4];
} Rect;

/* Expected colour at window pixel (x, y): the last rectangle of the list containing it, else clear. */
static const unsigned char *expected_at(const Rect *rects, int count, int x, int y) {
    const unsigned char *c = CLEAR_RGBA;
    int i;
    for (i = 0; i < count; ++i) {
        if (x >= rects[i].x0 && x < rects[i].x1 && y >= rects[i].y0 && y < rects[i].y1) {
            c = rects[i].rgba;
        }
    }
    return c;
}

/* Names the part of the image a pixel belongs to, so a failure says which edge is wrong. */
static const char *region_name(int x, int y) {
    if (x == RECT_X0 - 1 || x == RECT_X1 || y == RECT_Y0 - 1 || y == RECT_Y1) {
        if (x >= RECT_X0 - 1 && x <= RECT_X1 && y >= RECT_Y0 - 1 && y <= RECT_Y1) return "just outside an edge";
    }
    if (x >= RECT_X0 && x < RECT_X1 && y >= RECT_Y0 && y < RECT_Y1) {
        if (x == RECT_X0) return "left edge column";
        if (x == RECT_X1 - 1) return "right edge column";
        if (y == RECT_Y0) return "bottom edge row";
        if (y == RECT_Y1 - 1) return "top edge row";
        return "inside";
    }
    return "outside";
}

/*
 * Compares a caller's buffer with the expected image. order[] gives, for each byte of a pixel, the
 * RGBA channel it holds. Bytes of a row beyond the image width (row_pixels > W) must be untouched.
 */
static void check_buffer(const char *label, const unsigned char *buf, int bytes_per_pixel, const int *order,
                         int row_pixels, int y_up, const Rect *rects, int count) {
    int row, x, k, reported = 0;
    char what[256];
    for (row = 0; row < H; ++row) {
        const int y = y_up ? row : H - 1 - row; /* window y of this buffer row */
        const unsigned char *line = buf + (size_t)row * row_pixels * bytes_per_pixel;
        for (x = 0; x < W; ++x) {
            const unsigned char *want = expected_at(rects, count, x, y);
            for (k = 0; k < bytes_per_pixel; ++k) {
                const unsigned char got = line[x * bytes_per_pixel + k];
                ++api_checks;
                if (got != want[order[k]] && reported < 8) {
                    ++reported;
                    snprintf(what, sizeof what,
                             "%s: buffer row %d (window y %d) x %d (%s) byte %d: expected %d, got %d", label, row, y,
                             x, region_name(x, y), k, want[order[k]], got);
                    api_fail_line(what);
                }
            }
        }
        for (k = W * bytes_per_pixel; k < row_pixels * bytes_per_pixel; ++k) {
            ++api_checks;
            if (line[k] != SENTINEL && reported < 8) {
                ++reported;
                snprintf(what, sizeof what, "%s: row %d padding byte %d was overwritten (0x%02x)", label, row, k,
                         line[k]);
                api_fail_line(what);
            }
        }
    }
    if (reported == 8) {
        snprintf(what, sizeof what, "%s: (further mismatches not listed)", label);
        api_fail_line(what);
    }
}

/* Two triangles covering [x0, x1) x [y0, y1) at object depth z, counter-clockwise. */
static void draw_rect(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_TRIANGLES);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* The standard scene: clear, orthographic pixel-aligned projection, one rectangle, glFinish. */
static void draw_scene(void) {
    glViewport(0, 0, W, H);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4ub(RECT_RGBA[0], RECT_RGBA[1], RECT_RGBA[2], RECT_RGBA[3]);
    draw_rect(RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, 0.0f);
    glFinish();
}

static const int ORDER_RGBA[4] = {0, 1, 2, 3};
static const int ORDER_BGRA[4] = {2, 1, 0, 3};
static const int ORDER_RGB[3] = {0, 1, 2};

static void check_osmesa_queries(const char *label, GLint width, GLint height, GLint format, GLint y_up,
                                 GLint row_length) {
    GLint v;
    char what[128];
#define QUERY(pname, expected)                                                                                    \
    v = -12345;                                                                                                   \
    OSMesaGetIntegerv(pname, &v);                                                                                 \
    snprintf(what, sizeof what, "%s: OSMesaGetIntegerv(" #pname ")", label);                                      \
    check_int(what, expected, v)
    QUERY(OSMESA_WIDTH, width);
    QUERY(OSMESA_HEIGHT, height);
    QUERY(OSMESA_FORMAT, format);
    QUERY(OSMESA_TYPE, GL_UNSIGNED_BYTE);
    QUERY(OSMESA_Y_UP, y_up);
    QUERY(OSMESA_ROW_LENGTH, row_length);
    QUERY(OSMESA_MAX_WIDTH, 16384); /* Mesa's limit, the same as GL_MAX_VIEWPORT_DIMS */
    QUERY(OSMESA_MAX_HEIGHT, 16384);
#undef QUERY
}

static const Rect SCENE[1] = {{RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, {200, 100, 50, 255}}};

/* glReadPixels of the standard scene (already drawn in the current RGBA context). */
static void check_read_pixels(void) {
    static unsigned char full[W * H * 4];
    unsigned char packed[256];
    float floats[64];
    int x, y, k;
    char what[160];

    /* Default pack state: whole image, bottom row first, whatever OSMESA_Y_UP says. */
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, full);
    check_int("glReadPixels(full RGBA) error", GL_NO_ERROR, glGetError());
    check_buffer("glReadPixels RGBA/UNSIGNED_BYTE", full, 4, ORDER_RGBA, W, 1, SCENE, 1);

    /*
     * RGB bytes of the 5x4 block x 14..18, y 6..9 (it straddles the rectangle's bottom-left corner)
     * with PACK_ALIGNMENT 8, ROW_LENGTH 10, SKIP_PIXELS 2, SKIP_ROWS 1: a row is 10 * 3 = 30 bytes,
     * padded to 32; pixel (i, j) of the block lands at byte (1 + j) * 32 + (2 + i) * 3.
     */
    memset(packed, SENTINEL, sizeof packed);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 10);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glReadPixels(14, 6, 5, 4, GL_RGB, GL_UNSIGNED_BYTE, packed);
    check_int("glReadPixels(packed RGB) error", GL_NO_ERROR, glGetError());
    for (k = 0; k < (int)sizeof packed; ++k) {
        const int row = k / 32, col = (k % 32);
        const int in_block = row >= 1 && row <= 4 && col >= 6 && col < 6 + 15;
        int want = SENTINEL;
        if (in_block) {
            const int i = (col - 6) / 3, j = row - 1;
            want = expected_at(SCENE, 1, 14 + i, 6 + j)[(col - 6) % 3];
            snprintf(what, sizeof what, "glReadPixels packed RGB: pixel (%d, %d) channel %d (byte %d)", 14 + i,
                     6 + j, (col - 6) % 3, k);
        } else {
            snprintf(what, sizeof what, "glReadPixels packed RGB: byte %d outside the packed pixels", k);
        }
        check_int(what, want, packed[k]);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);

    /*
     * Floats of the 3x2 block x 38..40, y 31..32 (the top-right corner). An 8-bit channel v reads
     * back as v * (float)(1.0 / 255) (Mesa's conversion; v / 255.0f differs in the last bit for
     * about half the values, so this is exact, not approximate).
     */
    for (k = 0; k < 64; ++k) floats[k] = -1.0f;
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 4);
    glReadPixels(38, 31, 3, 2, GL_RGBA, GL_FLOAT, floats);
    check_int("glReadPixels(FLOAT) error", GL_NO_ERROR, glGetError());
    for (y = 0; y < 2; ++y) {
        for (x = 0; x < 4; ++x) {
            for (k = 0; k < 4; ++k) {
                const float got = floats[(y * 4 + x) * 4 + k];
                float want = -1.0f;
                if (x >= 1) want = (float)expected_at(SCENE, 1, 38 + x - 1, 31 + y)[k] * (float)(1.0 / 255);
                snprintf(what, sizeof what, "glReadPixels RGBA/FLOAT: slot (%d, %d) channel %d", x, y, k);
                check_float_exact(what, want, got);
            }
        }
    }
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

/* Depth: readback through glReadPixels, GL_LESS hiding farther and equal-depth rectangles. */
static void check_depth(void) {
    /* Object z maps to window z = (1 - z) / 2 under glOrtho(..., -1, 1): z 0.25 -> 0.375. */
    const float z_obj = 0.25f;
    /* Z24 value round(0.375 * 16777215) = 6291456 (0x600000). As a float it reads back as
       6291456 / 16777215 rounded to float. As a uint Mesa replicates the bits, (d << 8) | (d >> 16)
       = 0x60000060 (checked on Mesa for 4001 depths; the exactly rounded d * (2^32 - 1) / (2^24 - 1)
       differs for a quarter of them, though not for this one). Cleared depth 1.0 reads 1.0 and
       0xFFFFFFFF. */
    const float z_float = (float)(6291456.0 / 16777215.0);
    const GLuint z_uint = 0x60000060u;
    float depth[6 * 4];
    GLuint depth_u[4];
    static unsigned char full[W * H * 4];
    int x, y;
    char what[160];

    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    check_int("glIsEnabled(GL_DEPTH_TEST)", GL_TRUE, glIsEnabled(GL_DEPTH_TEST));
    {
        GLint func = 0;
        glGetIntegerv(GL_DEPTH_FUNC, &func);
        check_int("default GL_DEPTH_FUNC", GL_LESS, func);
    }
    glColor4ub(RECT_RGBA[0], RECT_RGBA[1], RECT_RGBA[2], RECT_RGBA[3]);
    draw_rect(RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, z_obj);

    /* 3x2 depth block x 15..17, y 7..8 (the bottom-left corner) with SKIP_PIXELS 1, SKIP_ROWS 2,
       ROW_LENGTH 6: slot (1 + i, 2 + j) holds pixel (15 + i, 7 + j); other slots stay -1. */
    for (x = 0; x < 6 * 4; ++x) depth[x] = -1.0f;
    glPixelStorei(GL_PACK_ROW_LENGTH, 6);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glReadPixels(15, 7, 3, 2, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    check_int("glReadPixels(DEPTH_COMPONENT) error", GL_NO_ERROR, glGetError());
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    for (y = 0; y < 4; ++y) {
        for (x = 0; x < 6; ++x) {
            float want = -1.0f;
            if (y >= 2 && x >= 1 && x <= 3) {
                const int px = 15 + x - 1, py = 7 + y - 2;
                want = (px >= RECT_X0 && py >= RECT_Y0) ? z_float : 1.0f;
            }
            snprintf(what, sizeof what, "glReadPixels DEPTH_COMPONENT/FLOAT slot (%d, %d)", x, y);
            check_float_exact(what, want, depth[y * 6 + x]);
        }
    }
    glReadPixels(15, 7, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth_u);
    check_int("depth as UNSIGNED_INT outside (15, 7)", 0xFFFFFFFFu, depth_u[0]);
    check_int("depth as UNSIGNED_INT outside (16, 7)", 0xFFFFFFFFu, depth_u[1]);
    check_int("depth as UNSIGNED_INT outside (15, 8)", 0xFFFFFFFFu, depth_u[2]);
    check_int("depth as UNSIGNED_INT inside (16, 8)", z_uint, depth_u[3]);

    /* A clear to 0.002 stores d = round(0.002 * 16777215) = 33554 (0x008312): bit replication gives
       0x00831200 where exact rounding would give 0x00831201. */
    glClearDepth(0.002);
    glClear(GL_DEPTH_BUFFER_BIT);
    glReadPixels(5, 40, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth_u);
    check_int("depth cleared to 0.002 as UNSIGNED_INT", 0x00831200u, depth_u[0]);
    glReadPixels(5, 40, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    check_float_exact("depth cleared to 0.002 as FLOAT", (float)(33554.0 / 16777215.0), depth[0]);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor4ub(RECT_RGBA[0], RECT_RGBA[1], RECT_RGBA[2], RECT_RGBA[3]);
    draw_rect(RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, z_obj);

    /* A farther rectangle over [8, 24) x [4, 20) in blue is hidden where it overlaps; an equal-depth
       green copy of the first one fails GL_LESS everywhere. */
    {
        static const Rect expect[2] = {{8, 4, 24, 20, {0, 0, 255, 255}},
                                       {RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, {200, 100, 50, 255}}};
        const int *order = ORDER_RGBA;
        glColor4ub(0, 0, 255, 255);
        draw_rect(8, 4, 24, 20, -0.5f); /* window z 0.75: behind the rectangle at 0.375 */
        glColor4ub(0, 255, 0, 255);
        draw_rect(RECT_X0, RECT_Y0, RECT_X1, RECT_Y1, z_obj); /* same depth: GL_LESS rejects */
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, full);
        check_buffer("depth test GL_LESS", full, 4, order, W, 1, expect, 2);
    }
    glDisable(GL_DEPTH_TEST);
}

static void check_depth_buffer_bytes(void) {
    static const struct {
        GLint depth_bits, stencil_bits, bytes;
    } cases[] = {{24, 0, 4}, {16, 0, 2}, {24, 8, 4}, {32, 0, 4}};
    static unsigned char buf[W * H * 4];
    unsigned i;
    char what[160];
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, cases[i].depth_bits, cases[i].stencil_bits, 0, NULL);
        GLint w = -1, h = -1, bpv = -1;
        void *ptr = NULL;
        snprintf(what, sizeof what, "OSMesaCreateContextExt(RGBA, %d, %d)", cases[i].depth_bits,
                 cases[i].stencil_bits);
        if (!check_true(what, c != NULL)) continue;
        snprintf(what, sizeof what, "OSMesaMakeCurrent (depth %d)", cases[i].depth_bits);
        check_int(what, GL_TRUE, OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H));
        glClear(GL_DEPTH_BUFFER_BIT);
        glFinish();
        snprintf(what, sizeof what, "OSMesaGetDepthBuffer (depth %d) result", cases[i].depth_bits);
        check_int(what, GL_TRUE, OSMesaGetDepthBuffer(c, &w, &h, &bpv, &ptr));
        snprintf(what, sizeof what, "OSMesaGetDepthBuffer (depth %d, stencil %d) bytes per value",
                 cases[i].depth_bits, cases[i].stencil_bits);
        check_int(what, cases[i].bytes, bpv);
        snprintf(what, sizeof what, "OSMesaGetDepthBuffer (depth %d) width", cases[i].depth_bits);
        check_int(what, W, w);
        snprintf(what, sizeof what, "OSMesaGetDepthBuffer (depth %d) height", cases[i].depth_bits);
        check_int(what, H, h);
        snprintf(what, sizeof what, "OSMesaGetDepthBuffer (depth %d) pointer", cases[i].depth_bits);
        check_true(what, ptr != NULL);
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c);
    }
}

/* The standard scene in another colour format: byte order of the caller's buffer. */
static void check_format(GLenum format, const char *label, int bytes_per_pixel, const int *order) {
    static unsigned char buf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(format, 24, 0, 0, NULL);
    char what[128];
    snprintf(what, sizeof what, "%s: OSMesaCreateContextExt", label);
    if (!check_true(what, c != NULL)) return;
    memset(buf, SENTINEL, sizeof buf);
    snprintf(what, sizeof what, "%s: OSMesaMakeCurrent", label);
    check_int(what, GL_TRUE, OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H));
    check_osmesa_queries(label, W, H, (GLint)format, 1, 0);
    draw_scene();
#ifdef FIXPIPE_API_TEST_ON_MESA
    if (format == OSMESA_RGB) {
        /* Mesa 22.3's llvmpipe writes rendered pixels of an OSMESA_RGB buffer 4 bytes apart
           (clears are correct), so only the clear is checked on Mesa: a clear-only frame. */
        printf("note: %s: rendered pixels not checked on Mesa (llvmpipe RGB render bug)\n", label);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_buffer(label, buf, bytes_per_pixel, order, W, 1, SCENE, 0);
    } else
#endif
        check_buffer(label, buf, bytes_per_pixel, order, W, 1, SCENE, 1);
    /* Bytes after the last pixel stay untouched (RGB uses 3 of the 4 bytes per pixel allotted). */
    if (bytes_per_pixel == 3) {
        int k, untouched = 1;
        for (k = W * H * 3; k < W * H * 4; ++k) untouched = untouched && buf[k] == SENTINEL;
        snprintf(what, sizeof what, "%s: bytes after the last pixel untouched", label);
        check_true(what, untouched);
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    static unsigned char padded[PADDED_ROW * H * 4];
    OSMesaContext ctx;

    check_true("OSMesaGetCurrentContext() is NULL before any MakeCurrent", OSMesaGetCurrentContext() == NULL);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check_true("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL) returns a context", ctx != NULL)) {
        return api_finish("api_end_to_end");
    }
    memset(buf, SENTINEL, sizeof buf);
    check_int("OSMesaMakeCurrent(ctx, 64x48 RGBA)", GL_TRUE, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    check_true("OSMesaGetCurrentContext() == ctx", OSMesaGetCurrentContext() == ctx);
    check_osmesa_queries("RGBA context", W, H, OSMESA_RGBA, 1, 0);
    check_int("glGetError after MakeCurrent", GL_NO_ERROR, glGetError());
    {
        GLint vp[4] = {-1, -1, -1, -1};
        glGetIntegerv(GL_VIEWPORT, vp);
        check_int("initial viewport x", 0, vp[0]);
        check_int("initial viewport y", 0, vp[1]);
        check_int("initial viewport width (buffer width)", W, vp[2]);
        check_int("initial viewport height (buffer height)", H, vp[3]);
    }

    /* Y_UP (default): buffer row 0 is the bottom of the image. */
    draw_scene();
    check_buffer("RGBA, Y_UP", buf, 4, ORDER_RGBA, W, 1, SCENE, 1);
    check_int("glGetError after the scene", GL_NO_ERROR, glGetError());

    check_read_pixels();
    check_depth();

    /* Y_UP off: buffer row 0 is the top. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    check_osmesa_queries("RGBA, Y_UP 0", W, H, OSMESA_RGBA, 0, 0);
    memset(buf, SENTINEL, sizeof buf);
    draw_scene();
    check_buffer("RGBA, Y_UP 0", buf, 4, ORDER_RGBA, W, 0, SCENE, 1);
    OSMesaPixelStore(OSMESA_Y_UP, 1);

    /* OSMESA_ROW_LENGTH 80: rows 80 pixels apart, the 16 pixels of padding per row untouched. */
    memset(padded, SENTINEL, sizeof padded);
    check_int("OSMesaMakeCurrent(ctx, padded buffer)", GL_TRUE,
              OSMesaMakeCurrent(ctx, padded, GL_UNSIGNED_BYTE, W, H));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, PADDED_ROW);
    check_osmesa_queries("RGBA, ROW_LENGTH 80", W, H, OSMESA_RGBA, 1, PADDED_ROW);
    draw_scene();
    check_buffer("RGBA, ROW_LENGTH 80", padded, 4, ORDER_RGBA, PADDED_ROW, 1, SCENE, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    check_true("OSMesaGetCurrentContext() is NULL after releasing", OSMesaGetCurrentContext() == NULL);
    OSMesaDestroyContext(ctx);

    check_format(OSMESA_BGRA, "BGRA context", 4, ORDER_BGRA);
    check_format(OSMESA_RGB, "RGB context", 3, ORDER_RGB);
    check_depth_buffer_bytes();

    return api_finish("api_end_to_end");
}
