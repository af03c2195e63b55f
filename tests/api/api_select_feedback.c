/* Selection and feedback (GL 1.5 sections 5.2, 5.3): hit records with names and depths for
   picking with gluPickMatrix, culling and clipping honoured, feedback tokens and window
   coordinates. Runs on fixpipe and on Mesa. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

#include "api_check.h"

enum { W = 100, H = 80 };

/* Three unit squares side by side in pixel coordinates, at window depths 0.25, 0.5, 0.75. */
static void draw_named_squares(void) {
  static const float z_ndc[3] = {-0.5f, 0.0f, 0.5f};
  glInitNames();
  glPushName(0);
  for (int i = 0; i < 3; ++i) {
    glLoadName((GLuint)(10 + i));
    glBegin(GL_QUADS);
    glVertex3f(10.0f + 30.0f * i, 10.0f, -z_ndc[i]); /* glOrtho negates z */
    glVertex3f(30.0f + 30.0f * i, 10.0f, -z_ndc[i]);
    glVertex3f(30.0f + 30.0f * i, 30.0f, -z_ndc[i]);
    glVertex3f(10.0f + 30.0f * i, 30.0f, -z_ndc[i]);
    glEnd();
  }
}

static unsigned word(float z) { return (unsigned)(long long)(4294967295.0f * z); }

int main(void) {
  static unsigned char pixels[W * H * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!check_true("context", ctx != NULL)) return api_finish("api_select_feedback");
  check_true("make current", OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H));

  GLuint buf[64];
  glSelectBuffer(64, buf);
  check_int("render mode returned from GL_RENDER", 0, glRenderMode(GL_SELECT));
  GLint mode = 0;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  check_int("GL_RENDER_MODE", GL_SELECT, mode);

  /* The whole window: all three squares hit, in drawing order, one name each. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  draw_named_squares();
  GLint hits = glRenderMode(GL_RENDER);
  check_int("hits over the whole window", 3, hits);
  static const float depth[3] = {0.25f, 0.5f, 0.75f};
  for (int i = 0; i < 3; ++i) {
    check_int("one name on the stack", 1, (int)buf[4 * i]);
    check_int("hit min z", (long long)word(depth[i]), (long long)buf[4 * i + 1]);
    check_int("hit max z", (long long)word(depth[i]), (long long)buf[4 * i + 2]);
    check_int("the square's name", 10 + i, (int)buf[4 * i + 3]);
  }

  /* Picking with gluPickMatrix around pixel (45, 20): only the middle square. */
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(64, buf);
  glRenderMode(GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(45.0, 20.0, 4.0, 4.0, viewport);
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  draw_named_squares();
  hits = glRenderMode(GL_RENDER);
  check_int("picked hits", 1, hits);
  check_int("picked name", 11, (int)buf[3]);

  /* Culled faces produce no hit; a nested name stack is recorded whole. */
  glSelectBuffer(64, buf);
  glRenderMode(GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_CULL_FACE);
  glInitNames();
  glPushName(7);
  glPushName(8);
  glBegin(GL_TRIANGLES); /* clockwise: culled */
  glVertex2f(10, 10); glVertex2f(10, 30); glVertex2f(30, 10);
  glEnd();
  glPopName();
  glBegin(GL_TRIANGLES); /* counter-clockwise: hit with names 7 */
  glVertex2f(10, 10); glVertex2f(30, 10); glVertex2f(10, 30);
  glEnd();
  glDisable(GL_CULL_FACE);
  hits = glRenderMode(GL_RENDER);
  check_int("culled triangle gives no hit", 1, hits);
  check_int("name count after pop", 1, (int)buf[0]);
  check_int("outer name", 7, (int)buf[3]);

  /* Overflow: a buffer too small for the record returns -1. */
  glSelectBuffer(2, buf);
  glRenderMode(GL_SELECT);
  draw_named_squares();
  check_int("select buffer overflow", -1, glRenderMode(GL_RENDER));
  glPopName();
  check_int("name-stack calls outside GL_SELECT are ignored", GL_NO_ERROR, glGetError());

  /* Feedback: a triangle in GL_3D gives its window coordinates; a pass-through marker. */
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(42.0f);
  glBegin(GL_TRIANGLES);
  glVertex3f(10, 20, 0); glVertex3f(50, 20, 0); glVertex3f(10, 60, 0);
  glEnd();
  glBegin(GL_POINTS);
  glVertex3f(5, 6, -0.5f);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  check_int("feedback values", 2 + 2 + 9 + 1 + 3, n);
  check_int("pass-through token", GL_PASS_THROUGH_TOKEN, (int)fb[0]);
  check_int("pass-through value", 42, (int)fb[1]);
  check_int("polygon token", GL_POLYGON_TOKEN, (int)fb[2]);
  check_int("polygon vertex count", 3, (int)fb[3]);
  /* The polygon's vertices are reported from the provoking-vertex-first order Mesa emits;
     check the set of x and y values rather than their order. */
  float sx = 0, sy = 0;
  for (int v = 0; v < 3; ++v) {
    sx += fb[4 + 3 * v];
    sy += fb[5 + 3 * v];
    check_true("feedback window z", fb[6 + 3 * v] == 0.5f);
  }
  check_true("feedback window x and y", sx == 70.0f && sy == 100.0f);
  check_int("point token", GL_POINT_TOKEN, (int)fb[13]);
  check_true("point window coordinates", fb[14] == 5.0f && fb[15] == 6.0f && fb[16] == 0.75f);

  /* Entering GL_SELECT needs a buffer: GL_INVALID_OPERATION, and (GL 1.5 section 2.5) the mode
     stays GL_RENDER. Mesa records the error but switches the mode anyway, so the mode is checked
     on fixpipe only. */
  OSMesaContext fresh = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  OSMesaMakeCurrent(fresh, pixels, GL_UNSIGNED_BYTE, W, H);
  glRenderMode(GL_SELECT);
  check_int("GL_SELECT without glSelectBuffer", GL_INVALID_OPERATION, glGetError());
#ifndef FIXPIPE_API_TEST_ON_MESA
  glGetIntegerv(GL_RENDER_MODE, &mode);
  check_int("failed glRenderMode leaves GL_RENDER", GL_RENDER, mode);
#endif
  OSMesaDestroyContext(fresh);
  OSMesaDestroyContext(ctx);
  return api_finish("api_select_feedback");
}
