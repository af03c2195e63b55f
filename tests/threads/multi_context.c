/* Several threads, each with its own OSMesa context, drawing at the same time (issue 11's API
 * misuse list; run under ThreadSanitizer by `tools/dev test --tsan`). Every thread's image must
 * equal the image the main thread rendered alone first, whatever the rasterizer threads do. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 256, H = 192, THREADS = 4, ROUNDS = 6 };

static void draw_scene(int variant) {
    static const GLubyte tex[4 * 4 * 4] = {
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
        0, 255, 255, 255, 255, 0, 255, 255, 128, 128, 128, 255, 255, 255, 255, 255,
        10, 20, 30, 255, 200, 100, 50, 255, 90, 180, 30, 255, 30, 60, 240, 255,
        0, 0, 0, 255, 64, 64, 64, 255, 128, 0, 64, 255, 255, 128, 0, 255};
    const float light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    int i;
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(20.0f + 10.0f * (float)variant, 1, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_QUADS);
    for (i = 0; i < 400; ++i) {
        const float x = -1.5f + 0.15f * (float)(i % 20), y = -1.5f + 0.15f * (float)(i / 20);
        glColor3f((float)(i % 7) / 7.0f, (float)(i % 5) / 5.0f, 0.5f);
        glNormal3f(0.1f * x, 0.1f * y, 1.0f);
        glVertex3f(x, y, 0.1f * x * y);
        glVertex3f(x + 0.15f, y, 0.1f * (x + 0.15f) * y);
        glVertex3f(x + 0.15f, y + 0.15f, 0.1f * (x + 0.15f) * (y + 0.15f));
        glVertex3f(x, y + 0.15f, 0.1f * x * (y + 0.15f));
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 0.6f);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex3f(-1.2f, -1.0f, 0.5f);
    glTexCoord2f(2, 0); glVertex3f(1.2f, -1.0f, 0.5f);
    glTexCoord2f(1, 2); glVertex3f(0.0f, 1.2f, 0.5f);
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glFinish();
}

static unsigned char reference[2][W * H * 4];

static int render(int variant, unsigned char *out) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) return 0;
    if (!OSMesaMakeCurrent(ctx, out, GL_UNSIGNED_BYTE, W, H)) {
        OSMesaDestroyContext(ctx);
        return 0;
    }
    draw_scene(variant);
    const int ok = glGetError() == GL_NO_ERROR;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return ok;
}

static void *worker(void *arg) {
    const int id = (int)(size_t)arg;
    unsigned char *image = malloc(W * H * 4);
    int round, failures = 0;
    for (round = 0; round < ROUNDS; ++round) {
        const int variant = (id + round) % 2;
        memset(image, 0, W * H * 4);
        if (!render(variant, image) || memcmp(image, reference[variant], W * H * 4) != 0) {
            fprintf(stderr, "thread %d, round %d: the image differs from the single-threaded one\n", id, round);
            ++failures;
        }
    }
    free(image);
    return (void *)(size_t)failures;
}

int main(void) {
    pthread_t threads[THREADS];
    int i, failures = 0;
    if (!render(0, reference[0]) || !render(1, reference[1])) {
        fprintf(stderr, "could not render the reference images\n");
        return 1;
    }
    for (i = 0; i < THREADS; ++i) pthread_create(&threads[i], NULL, worker, (void *)(size_t)i);
    for (i = 0; i < THREADS; ++i) {
        void *result;
        pthread_join(threads[i], &result);
        failures += (int)(size_t)result;
    }
    /* Nothing is current on this thread any more: calls are no-ops, never crashes. */
    glClear(GL_COLOR_BUFFER_BIT);
    printf("%d passed, %d failed\n", THREADS * ROUNDS - failures, failures);
    return failures ? 1 : 0;
}
