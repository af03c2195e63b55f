/* An ordinary OSMesa program, written for Mesa's libOSMesa and built unchanged against fixpipe by the
 * install test:  cc osmesa_pixels.c $(pkg-config --cflags --libs fixpipe) -lm
 * It clears a 64x64 RGBA buffer, draws a red rectangle in front of a partly overlapping green one
 * with the depth test on, and checks every pixel of the buffer. Exit 0 when all are right, 1 (with
 * the first wrong pixel) otherwise.
 *
 * Expected values (OpenGL 1.5 + Mesa's rules): colours quantize as round(c * 255), so the clear
 * colour (0.2, 0.4, 0.6, 1.0) is (51, 102, 153, 255); with gluOrtho2D(0, 64, 0, 64) and a viewport
 * of the buffer, a rectangle with integer corners covers exactly the pixels whose centres
 * (x + 0.5, y + 0.5) lie inside it; row 0 of the buffer is the bottom row (OSMESA_Y_UP default). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdio.h>
#include <stdlib.h>

#define W 64
#define H 64

static void rectangle(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static int inside(int x, int y, int x0, int y0, int x1, int y1) { return x >= x0 && x < x1 && y >= y0 && y < y1; }

int main(void) {
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H) || OSMesaGetCurrentContext() != ctx) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }

    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, W, 0, H); /* z_window = (1 - z) / 2: larger z is nearer */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glColor3f(1.0f, 0.0f, 0.0f);
    rectangle(16, 16, 48, 40, 0.5f); /* near */
    glColor3f(0.0f, 1.0f, 0.0f);
    rectangle(8, 32, 40, 56, -0.5f); /* far, drawn later: hidden where it overlaps the red one */
    glFinish();
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "GL error\n");
        return 1;
    }

    int wrong = 0;
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const unsigned char *p = buffer + (y * W + x) * 4;
            unsigned char e[4] = {51, 102, 153, 255};
            if (inside(x, y, 16, 16, 48, 40)) {
                e[0] = 255; e[1] = 0; e[2] = 0;
            } else if (inside(x, y, 8, 32, 40, 56)) {
                e[0] = 0; e[1] = 255; e[2] = 0;
            }
            if (p[0] != e[0] || p[1] != e[1] || p[2] != e[2] || p[3] != e[3]) {
                if (wrong == 0)
                    fprintf(stderr, "pixel (%d, %d) is (%d, %d, %d, %d), expected (%d, %d, %d, %d)\n", x, y, p[0],
                            p[1], p[2], p[3], e[0], e[1], e[2], e[3]);
                ++wrong;
            }
        }
    }
    OSMesaDestroyContext(ctx);
    if (wrong) {
        fprintf(stderr, "%d of %d pixels wrong\n", wrong, W * H);
        return 1;
    }
    printf("all %d pixels right\n", W * H);
    return 0;
}
