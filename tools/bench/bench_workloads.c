/* fixpipe-bench / fixpipe-bench-mesa: the GL workloads of the benchmark suite (fixpipe issue 10).
 *
 * Written only against the GL/GLU/OSMesa C API and compiled twice: once against fixpipe's headers and
 * libfixpipe, once against the system's Mesa headers, libOSMesa and libGLU. One process renders one
 * workload: it creates an off-screen RGBA context with a depth buffer, renders --warmup untimed
 * frames (W3, W4 and W5 draw only part of the scene in them, see g_warmup_frame), then --frames
 * timed frames (each ended by glFinish), and prints one line of JSON:
 *   {"workload":"W2","width":640,"height":480,"frames":3,"seconds_per_frame":0.0123,"checksum":...}
 * The checksum (a sum over the final colour buffer) keeps the work observable and lets the driver
 * see that both builds drew something.
 *
 *   fixpipe-bench W2|W3|W4|W5|W6|W7 [--size WxH] [--grid N] [--frames N] [--warmup N] [--small]
 * --small: a tiny size for the smoke test (64x48, grids of 16).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct options {
  const char *workload;
  int width, height;
  int grid;   /* quads per side (W2, W3, W4, W6); primitives count for W7 is derived from it */
  int frames, warmup;
};

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void usage(void) {
  fprintf(stderr, "usage: fixpipe-bench W2|W3|W4|W5|W6|W7 [--size WxH] [--grid N] [--frames N] "
                  "[--warmup N] [--small]\n");
  exit(2);
}

/* --- shared scene helpers ------------------------------------------------------------------------ */

static double height_at(double x, double y) { return exp(-(x * x + y * y) * 2.0); }

static void setup_camera(const struct options *o) {
  glViewport(0, 0, o->width, o->height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)o->width / (double)o->height, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2.2, -2.6, 2.0, 0.0, 0.0, 0.2, 0.0, 0.0, 1.0);
}

static void setup_lighting(void) {
  static const GLfloat light_pos[4] = {1.0f, -1.0f, 2.0f, 0.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
}

/* A height field on [-1,1]^2 with (grid+1)^2 vertices: positions, normals, colours, texcoords. */
struct mesh {
  int n; /* vertices per side */
  GLfloat *pos, *nrm, *col, *tex;
  GLuint *idx; /* 6 indices per quad, two triangles */
  size_t index_count;
};

static void mesh_build(struct mesh *m, int grid) {
  m->n = grid + 1;
  size_t count = (size_t)m->n * (size_t)m->n;
  m->pos = malloc(count * 3 * sizeof(GLfloat));
  m->nrm = malloc(count * 3 * sizeof(GLfloat));
  m->col = malloc(count * 4 * sizeof(GLfloat));
  m->tex = malloc(count * 2 * sizeof(GLfloat));
  m->index_count = (size_t)grid * (size_t)grid * 6;
  m->idx = malloc(m->index_count * sizeof(GLuint));
  if (!m->pos || !m->nrm || !m->col || !m->tex || !m->idx) {
    fprintf(stderr, "fixpipe-bench: out of memory\n");
    exit(1);
  }
  double h = 2.0 / grid;
  for (int j = 0; j < m->n; ++j) {
    for (int i = 0; i < m->n; ++i) {
      size_t v = (size_t)j * m->n + i;
      double x = -1.0 + i * h, y = -1.0 + j * h, z = height_at(x, y);
      double dzdx = (height_at(x + 1e-3, y) - height_at(x - 1e-3, y)) / 2e-3;
      double dzdy = (height_at(x, y + 1e-3) - height_at(x, y - 1e-3)) / 2e-3;
      double len = sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
      m->pos[v * 3 + 0] = (GLfloat)x;
      m->pos[v * 3 + 1] = (GLfloat)y;
      m->pos[v * 3 + 2] = (GLfloat)z;
      m->nrm[v * 3 + 0] = (GLfloat)(-dzdx / len);
      m->nrm[v * 3 + 1] = (GLfloat)(-dzdy / len);
      m->nrm[v * 3 + 2] = (GLfloat)(1.0 / len);
      m->col[v * 4 + 0] = (GLfloat)(0.2 + 0.8 * z);
      m->col[v * 4 + 1] = (GLfloat)(0.4 + 0.3 * (x + 1.0) * 0.5);
      m->col[v * 4 + 2] = (GLfloat)(1.0 - 0.8 * z);
      m->col[v * 4 + 3] = 1.0f;
      m->tex[v * 2 + 0] = (GLfloat)((x + 1.0) * 4.0);
      m->tex[v * 2 + 1] = (GLfloat)((y + 1.0) * 4.0);
    }
  }
  size_t k = 0;
  for (int j = 0; j < grid; ++j) {
    for (int i = 0; i < grid; ++i) {
      GLuint a = (GLuint)(j * m->n + i), b = a + 1, c = a + (GLuint)m->n, d = c + 1;
      m->idx[k++] = a; m->idx[k++] = b; m->idx[k++] = d;
      m->idx[k++] = a; m->idx[k++] = d; m->idx[k++] = c;
    }
  }
}

static void mesh_free(struct mesh *m) {
  free(m->pos); free(m->nrm); free(m->col); free(m->tex); free(m->idx);
}

/* Warm-up frames run the same state and code paths as the timed frames, but the two heaviest
 * workloads (W3/W4, W5) draw only a part of their primitives in them (1/16 of the triangles, 2 of the
 * 20 quads): enough for Mesa to compile its shader variants and for both to touch their buffers,
 * without a 10-30 s warm-up frame on fixpipe. */
static int g_warmup_frame = 0;

static size_t triangle_index_count(const struct mesh *m) {
  return g_warmup_frame ? (m->index_count / 16) / 3 * 3 : m->index_count;
}

static void clear_frame(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* --- the workloads --------------------------------------------------------------------------------- */

/* W2: grid x grid lit Gouraud quads, immediate mode (glBegin(GL_QUADS), glColor/glNormal/glVertex). */
static void frame_w2(const struct mesh *m) {
  clear_frame();
  int n = m->n;
  glBegin(GL_QUADS);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      size_t q[4] = {(size_t)j * n + i, (size_t)j * n + i + 1, (size_t)(j + 1) * n + i + 1,
                     (size_t)(j + 1) * n + i};
      for (int c = 0; c < 4; ++c) {
        glColor4fv(m->col + q[c] * 4);
        glNormal3fv(m->nrm + q[c] * 3);
        glVertex3fv(m->pos + q[c] * 3);
      }
    }
  }
  glEnd();
}

/* W3: the lit smooth grid as vertex arrays, one glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT). */
static void frame_w3(const struct mesh *m) {
  clear_frame();
  glDrawElements(GL_TRIANGLES, (GLsizei)triangle_index_count(m), GL_UNSIGNED_INT, m->idx);
}

/* W4: the same triangles as W3, in immediate mode. */
static void frame_w4(const struct mesh *m) {
  clear_frame();
  glBegin(GL_TRIANGLES);
  size_t count = triangle_index_count(m);
  for (size_t k = 0; k < count; ++k) {
    size_t v = m->idx[k];
    glColor4fv(m->col + v * 4);
    glNormal3fv(m->nrm + v * 3);
    glVertex3fv(m->pos + v * 3);
  }
  glEnd();
}

/* W5: 20 blended full-screen quads (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), no depth test. */
static void frame_w5(void) {
  clear_frame();
  glBegin(GL_QUADS);
  int layers = g_warmup_frame ? 2 : 20;
  for (int k = 0; k < layers; ++k) {
    float t = (float)k / 19.0f;
    glColor4f(t, 0.5f * (1.0f - t), 1.0f - t, 0.25f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glColor4f(1.0f - t, t, 0.5f, 0.35f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
  }
  glEnd();
}

/* W6: the height plot textured (LINEAR_MIPMAP_LINEAR, MODULATE with lighting), as vertex arrays. */
static void frame_w6(const struct mesh *m) {
  clear_frame();
  glDrawElements(GL_TRIANGLES, (GLsizei)m->index_count, GL_UNSIGNED_INT, m->idx);
}

static GLuint make_texture(void) {
  enum { TS = 256 };
  static GLubyte texels[TS * TS * 4];
  for (int y = 0; y < TS; ++y) {
    for (int x = 0; x < TS; ++x) {
      GLubyte *p = texels + ((size_t)y * TS + x) * 4;
      int check = ((x / 16) + (y / 16)) & 1;
      p[0] = (GLubyte)(check ? 230 : 40 + x / 2);
      p[1] = (GLubyte)(check ? 200 : 60 + y / 2);
      p[2] = (GLubyte)(check ? 90 : 180);
      p[3] = 255;
    }
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, TS, TS, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  return tex;
}

/* W7: lines and points: count GL_LINES segments, count 1-pixel points and count/4 4-pixel points,
 * spread over the window in pixel coordinates by a fixed pseudo-random sequence. */
struct lines_points {
  int count;
  GLfloat *line_xy, *line_rgb, *point_xy;
};

static unsigned lcg_next(unsigned *s) {
  *s = *s * 1664525u + 1013904223u;
  return *s >> 8;
}

static void lines_points_build(struct lines_points *lp, int count, int width, int height) {
  lp->count = count;
  lp->line_xy = malloc((size_t)count * 4 * sizeof(GLfloat));
  lp->line_rgb = malloc((size_t)count * 3 * sizeof(GLfloat));
  lp->point_xy = malloc((size_t)count * 2 * sizeof(GLfloat));
  if (!lp->line_xy || !lp->line_rgb || !lp->point_xy) {
    fprintf(stderr, "fixpipe-bench: out of memory\n");
    exit(1);
  }
  unsigned s = 12345u;
  float maxlen = (float)(width < height ? width : height) * 0.2f;
  for (int k = 0; k < count; ++k) {
    float x = (float)(lcg_next(&s) % (unsigned)width) + 0.5f;
    float y = (float)(lcg_next(&s) % (unsigned)height) + 0.5f;
    float dx = ((float)(lcg_next(&s) % 2001u) / 1000.0f - 1.0f) * maxlen;
    float dy = ((float)(lcg_next(&s) % 2001u) / 1000.0f - 1.0f) * maxlen;
    lp->line_xy[k * 4 + 0] = x;
    lp->line_xy[k * 4 + 1] = y;
    lp->line_xy[k * 4 + 2] = x + dx;
    lp->line_xy[k * 4 + 3] = y + dy;
    for (int c = 0; c < 3; ++c) lp->line_rgb[k * 3 + c] = (float)(lcg_next(&s) % 256u) / 255.0f;
    lp->point_xy[k * 2 + 0] = (float)(lcg_next(&s) % (unsigned)width) + 0.5f;
    lp->point_xy[k * 2 + 1] = (float)(lcg_next(&s) % (unsigned)height) + 0.5f;
  }
}

static void frame_w7(const struct lines_points *lp) {
  clear_frame();
  glBegin(GL_LINES);
  for (int k = 0; k < lp->count; ++k) {
    glColor3fv(lp->line_rgb + k * 3);
    glVertex2fv(lp->line_xy + k * 4);
    glVertex2fv(lp->line_xy + k * 4 + 2);
  }
  glEnd();
  glPointSize(1.0f);
  glColor3f(1.0f, 1.0f, 0.8f);
  glBegin(GL_POINTS);
  for (int k = 0; k < lp->count; ++k) glVertex2fv(lp->point_xy + k * 2);
  glEnd();
  glPointSize(4.0f);
  glColor3f(0.3f, 1.0f, 0.5f);
  glBegin(GL_POINTS);
  for (int k = 0; k < lp->count; k += 4) glVertex2fv(lp->point_xy + k * 2);
  glEnd();
}

/* --- main ------------------------------------------------------------------------------------------ */

static int parse_int(const char *s, int lo) {
  char *end = NULL;
  long v = strtol(s, &end, 10);
  if (!end || *end != '\0' || v < lo || v > 100000000L) usage();
  return (int)v;
}

int main(int argc, char **argv) {
  if (argc < 2) usage();
  struct options o = {argv[1], 0, 0, 0, 3, 1};
  int small = 0;
  for (int a = 2; a < argc; ++a) {
    if (strcmp(argv[a], "--small") == 0) {
      small = 1;
    } else if (a + 1 < argc && strcmp(argv[a], "--size") == 0) {
      if (sscanf(argv[++a], "%dx%d", &o.width, &o.height) != 2 || o.width < 1 || o.height < 1) usage();
    } else if (a + 1 < argc && strcmp(argv[a], "--grid") == 0) {
      o.grid = parse_int(argv[++a], 1);
    } else if (a + 1 < argc && strcmp(argv[a], "--frames") == 0) {
      o.frames = parse_int(argv[++a], 1);
    } else if (a + 1 < argc && strcmp(argv[a], "--warmup") == 0) {
      o.warmup = parse_int(argv[++a], 0);
    } else {
      usage();
    }
  }
  /* Defaults: the sizes of the suite (issue 10). */
  int id = 0;
  if (strlen(o.workload) == 2 && o.workload[0] == 'W' && o.workload[1] >= '2' && o.workload[1] <= '7')
    id = o.workload[1] - '0';
  if (id == 0) usage();
  int def_w = 1920, def_h = 1080, def_grid = 1000;
  if (id == 2) { def_w = 640; def_h = 480; def_grid = 256; }
  if (id == 6) def_grid = 200;
  if (id == 7) def_grid = 20000; /* segments and 1-pixel points */
  if (small) { def_w = 64; def_h = 48; def_grid = 16; }
  if (o.width == 0) { o.width = def_w; o.height = def_h; }
  if (o.grid == 0) o.grid = def_grid;

  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx) {
    fprintf(stderr, "fixpipe-bench: OSMesaCreateContextExt failed\n");
    return 1;
  }
  GLubyte *buffer = malloc((size_t)o.width * (size_t)o.height * 4);
  if (!buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, o.width, o.height)) {
    fprintf(stderr, "fixpipe-bench: OSMesaMakeCurrent failed\n");
    return 1;
  }

  struct mesh m;
  memset(&m, 0, sizeof m);
  struct lines_points lp;
  memset(&lp, 0, sizeof lp);
  if (id == 2 || id == 3 || id == 4 || id == 6) {
    mesh_build(&m, o.grid);
    setup_camera(&o);
    setup_lighting();
    if (id == 3 || id == 6) {
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_NORMAL_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, m.pos);
      glNormalPointer(GL_FLOAT, 0, m.nrm);
      glColorPointer(4, GL_FLOAT, 0, m.col);
    }
    if (id == 6) {
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(2, GL_FLOAT, 0, m.tex);
      make_texture();
    }
  } else if (id == 5) {
    glViewport(0, 0, o.width, o.height);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glViewport(0, 0, o.width, o.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, o.width, 0.0, o.height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lines_points_build(&lp, o.grid, o.width, o.height);
  }

  double seconds = 0.0;
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    g_warmup_frame = f < o.warmup;
    double t0 = now_seconds();
    switch (id) {
      case 2: frame_w2(&m); break;
      case 3: frame_w3(&m); break;
      case 4: frame_w4(&m); break;
      case 5: frame_w5(); break;
      case 6: frame_w6(&m); break;
      default: frame_w7(&lp); break;
    }
    glFinish();
    double t1 = now_seconds();
    if (f >= o.warmup) seconds += t1 - t0;
  }
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    fprintf(stderr, "fixpipe-bench: %s ended with GL error 0x%04x\n", o.workload, (unsigned)err);
    return 1;
  }
  unsigned long long checksum = 0;
  for (size_t k = 0; k < (size_t)o.width * (size_t)o.height * 4; ++k) checksum += buffer[k];
  const char *version = (const char *)glGetString(GL_VERSION);
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  printf("{\"workload\":\"%s\",\"width\":%d,\"height\":%d,\"grid\":%d,\"frames\":%d,"
         "\"seconds_per_frame\":%.6f,\"checksum\":%llu,\"gl_version\":\"%s\",\"gl_renderer\":\"%s\"}\n",
         o.workload, o.width, o.height, o.grid, o.frames, seconds / o.frames, checksum,
         version ? version : "?", renderer ? renderer : "?");
  mesh_free(&m);
  free(lp.line_xy); free(lp.line_rgb); free(lp.point_xy);
  OSMesaDestroyContext(ctx);
  free(buffer);
  return checksum == 0 ? 1 : 0;
}
