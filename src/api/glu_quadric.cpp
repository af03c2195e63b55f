// GLU 1.3 quadrics (gluNewQuadric ... gluPartialDisk), written against the public GL C API only.
//
// fixpipe's pictures are compared with Mesa + libGLU 9 pixel for pixel, so every shape sends the
// same GL calls with the same float values as SGI's GLU: the same primitives in the same order,
// the same vertex, normal and texture coordinate for every vertex, each value computed with the
// same precision (the angle and the cached sines and cosines are floats, sin/cos are taken in
// double) and the same operation order. tests/glut/quadric_stream.c checks this call for call and
// bit for bit against Mesa's libGLU.
//
// Where SGI's GLU reads values it never computed (flat normals with GLU_POINT or GLU_SILHOUETTE,
// the bottom-cap apex normal of a smooth sphere with more stacks than slices) this file uses the
// smooth normals, respectively 0: the only differences from libGLU, and not reproducible there.
//
// The entry points can be renamed at compile time (FIXPIPE_GLU_ENTRY), as in glu.cpp.

#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <new>

#ifndef FIXPIPE_GLU_ENTRY
#define FIXPIPE_GLU_ENTRY(name) name
#endif

struct GLUquadric {
  GLenum normals = GLU_SMOOTH;
  bool texture = false;
  GLenum orientation = GLU_OUTSIDE;
  GLenum style = GLU_FILL;
  void(GLAPIENTRY *error)(GLenum) = nullptr;
};

namespace {

constexpr double kPi = 3.14159265358979323846;
// Largest number of slices (and sphere stacks) GLU draws; more are clamped to this.
constexpr int kMaxSlices = 239;

void report(GLUquadric *q, GLenum code) {
  if (q->error) q->error(code);
}

// sin and cos of a float angle, taken in double and rounded to float.
float fsin(float a) { return static_cast<float>(std::sin(static_cast<double>(a))); }
float fcos(float a) { return static_cast<float>(std::cos(static_cast<double>(a))); }

// Texture coordinate along a count: 1 - i/n in float.
float rev(int i, int n) { return 1 - static_cast<float>(i) / n; }
float frac(int i, int n) { return static_cast<float>(i) / n; }

// radius - delta * (j / n): the float quotient and product, subtracted from the double radius.
float ring_radius(double radius, float delta, int j, int n) {
  return static_cast<float>(radius - delta * (static_cast<float>(j) / n));
}

struct Trig {
  float s[kMaxSlices + 2];
  float c[kMaxSlices + 2];
};

// ---- Cylinder --------------------------------------------------------------------------------------

void cylinder(GLUquadric *q, double base, double top, double height, int slices, int stacks) {
  if (slices > kMaxSlices) slices = kMaxSlices;
  if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) {
    report(q, GLU_INVALID_VALUE);
    return;
  }
  const float delta = static_cast<float>(base - top);
  const float length = static_cast<float>(std::sqrt(delta * delta + height * height));
  if (length == 0.0f) {
    report(q, GLU_INVALID_VALUE);
    return;
  }
  const bool outside = q->orientation == GLU_OUTSIDE;
  const float z_normal = delta / length;
  const float xy_ratio = static_cast<float>(height / length);
  const float signed_ratio = outside ? xy_ratio : -xy_ratio;

  Trig pos, smooth, flat; // vertex directions, vertex normals, face normals (half a slice back)
  for (int i = 0; i < slices; ++i) {
    const float a = static_cast<float>(2 * kPi * i / slices);
    smooth.s[i] = static_cast<float>(signed_ratio * std::sin(static_cast<double>(a)));
    smooth.c[i] = static_cast<float>(signed_ratio * std::cos(static_cast<double>(a)));
    pos.s[i] = fsin(a);
    pos.c[i] = fcos(a);
    const float b = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    flat.s[i] = static_cast<float>(signed_ratio * std::sin(static_cast<double>(b)));
    flat.c[i] = static_cast<float>(signed_ratio * std::cos(static_cast<double>(b)));
  }
  for (Trig *t : {&pos, &smooth, &flat}) {
    t->s[slices] = t->s[0];
    t->c[slices] = t->c[0];
  }

  auto z_at = [&](int j) { return static_cast<float>(j * height / stacks); };
  auto ring_normal = [&](int i) {
    if (q->normals == GLU_FLAT) glNormal3f(flat.s[i], flat.c[i], z_normal);
    else if (q->normals == GLU_SMOOTH) glNormal3f(smooth.s[i], smooth.c[i], z_normal);
  };
  auto point = [&](int i, int j, float r, float z) {
    if (q->texture) glTexCoord2f(rev(i, slices), frac(j, stacks));
    glVertex3f(r * pos.s[i], r * pos.c[i], z);
  };
  auto ring = [&](int j) {
    const float r = ring_radius(base, delta, j, stacks), z = z_at(j);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      ring_normal(i);
      point(i, j, r, z);
    }
    glEnd();
  };

  switch (q->style) {
  case GLU_FILL:
    for (int j = 0; j < stacks; ++j) {
      const float z0 = z_at(j), z1 = z_at(j + 1);
      const float r0 = ring_radius(base, delta, j, stacks), r1 = ring_radius(base, delta, j + 1, stacks);
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        ring_normal(i);
        if (outside) {
          point(i, j, r0, z0);
          point(i, j + 1, r1, z1);
        } else {
          point(i, j + 1, r1, z1);
          point(i, j, r0, z0);
        }
      }
      glEnd();
    }
    break;
  case GLU_POINT:
    glBegin(GL_POINTS);
    for (int i = 0; i < slices; ++i) {
      if (q->normals != GLU_NONE) glNormal3f(smooth.s[i], smooth.c[i], z_normal);
      for (int j = 0; j <= stacks; ++j) point(i, j, ring_radius(base, delta, j, stacks), z_at(j));
    }
    glEnd();
    break;
  case GLU_LINE:
  case GLU_SILHOUETTE:
    if (q->style == GLU_LINE)
      for (int j = 1; j < stacks; ++j) ring(j);
    ring(0);
    ring(stacks);
    for (int i = 0; i < slices; ++i) {
      if (q->normals != GLU_NONE) glNormal3f(smooth.s[i], smooth.c[i], 0.0f);
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) point(i, j, ring_radius(base, delta, j, stacks), z_at(j));
      glEnd();
    }
    break;
  default:
    break;
  }
}

// ---- Disks --------------------------------------------------------------------------------------------

void partial_disk(GLUquadric *q, double inner, double outer, int slices, int loops, double start, double sweep) {
  if (slices > kMaxSlices) slices = kMaxSlices;
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) {
    report(q, GLU_INVALID_VALUE);
    return;
  }
  // As in SGI's GLU, a sweep below -360 degrees becomes a full turn.
  if (sweep < -360.0 || sweep > 360.0) sweep = 360.0;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const bool full = sweep == 360.0;
  const int spokes = full ? slices : slices + 1;
  const float delta = static_cast<float>(outer - inner);
  const bool outside = q->orientation == GLU_OUTSIDE;

  Trig t;
  const float offset = static_cast<float>(start / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const float a = static_cast<float>(offset + ((kPi * sweep) / 180.0) * i / slices);
    t.s[i] = fsin(a);
    t.c[i] = fcos(a);
  }
  if (full) {
    t.s[slices] = t.s[0];
    t.c[slices] = t.c[0];
  }
  if (q->normals != GLU_NONE) glNormal3f(0.0f, 0.0f, outside ? 1.0f : -1.0f);

  auto radius_at = [&](int j) { return ring_radius(outer, delta, j, loops); };
  auto point = [&](int i, float r) {
    if (q->texture) {
      const float tr = static_cast<float>(r / outer / 2);
      glTexCoord2f(static_cast<float>(tr * t.s[i] + 0.5), static_cast<float>(tr * t.c[i] + 0.5));
    }
    glVertex3f(r * t.s[i], r * t.c[i], 0.0f);
  };
  auto ring = [&](int j) {
    const float r = radius_at(j);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) point(i, r);
    glEnd();
  };
  auto spoke = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) point(i, radius_at(j));
    glEnd();
  };

  switch (q->style) {
  case GLU_FILL: {
    int bands = loops;
    if (inner == 0.0) {
      bands = loops - 1;
      glBegin(GL_TRIANGLE_FAN);
      if (q->texture) glTexCoord2f(0.5f, 0.5f);
      glVertex3f(0.0f, 0.0f, 0.0f);
      const float r = radius_at(loops - 1);
      if (outside)
        for (int i = slices; i >= 0; --i) point(i, r);
      else
        for (int i = 0; i <= slices; ++i) point(i, r);
      glEnd();
    }
    for (int j = 0; j < bands; ++j) {
      const float r0 = radius_at(j), r1 = radius_at(j + 1);
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (outside) {
          point(i, r0);
          point(i, r1);
        } else {
          point(i, r1);
          point(i, r0);
        }
      }
      glEnd();
    }
    break;
  }
  case GLU_POINT:
    glBegin(GL_POINTS);
    for (int i = 0; i < spokes; ++i)
      for (int j = 0; j <= loops; ++j) point(i, radius_at(j));
    glEnd();
    break;
  case GLU_LINE:
    if (inner == outer) {
      // A single circle of radius inner (texture coordinates on the unit circle).
      glBegin(GL_LINE_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (q->texture) glTexCoord2f(static_cast<float>(t.s[i] / 2 + 0.5), static_cast<float>(t.c[i] / 2 + 0.5));
        glVertex3f(static_cast<float>(inner * t.s[i]), static_cast<float>(inner * t.c[i]), 0.0f);
      }
      glEnd();
      break;
    }
    for (int j = 0; j <= loops; ++j) ring(j);
    for (int i = 0; i < spokes; ++i) spoke(i);
    break;
  case GLU_SILHOUETTE:
    if (sweep < 360.0) {
      spoke(0);
      spoke(slices);
    }
    ring(0);
    if (inner != outer) ring(loops);
    break;
  default:
    break;
  }
}

// ---- Sphere --------------------------------------------------------------------------------------------

void sphere(GLUquadric *q, double radius, int slices, int stacks) {
  if (slices > kMaxSlices) slices = kMaxSlices;
  if (stacks > kMaxSlices) stacks = kMaxSlices;
  if (slices < 2 || stacks < 1 || radius < 0.0) {
    report(q, GLU_INVALID_VALUE);
    return;
  }
  const bool outside = q->orientation == GLU_OUTSIDE;
  const GLenum normals = q->normals;

  // around: angles about z (a: vertices, fa: face normals half a slice back);
  // down: angles from +z (b: vertex positions times radius, nb: vertex normals, fb: face normals).
  Trig a, fa, b, nb, fb;
  for (int i = 0; i < slices; ++i) {
    const float ang = static_cast<float>(2 * kPi * i / slices);
    a.s[i] = fsin(ang);
    a.c[i] = fcos(ang);
    const float fang = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    fa.s[i] = fsin(fang);
    fa.c[i] = fcos(fang);
  }
  for (int j = 0; j <= stacks; ++j) {
    const float ang = static_cast<float>(kPi * j / stacks);
    const double s = std::sin(static_cast<double>(ang)), c = std::cos(static_cast<double>(ang));
    nb.s[j] = static_cast<float>(outside ? s : -s);
    nb.c[j] = static_cast<float>(outside ? c : -c);
    b.s[j] = static_cast<float>(radius * s);
    b.c[j] = static_cast<float>(radius * c);
    const float fang = static_cast<float>(kPi * (j - 0.5) / stacks);
    const double fs = std::sin(static_cast<double>(fang)), fc = std::cos(static_cast<double>(fang));
    fb.s[j] = static_cast<float>(outside ? fs : -fs);
    fb.c[j] = static_cast<float>(outside ? fc : -fc);
  }
  b.s[0] = 0; // the poles are exact points
  b.s[stacks] = 0;
  a.s[slices] = a.s[0];
  a.c[slices] = a.c[0];
  fa.s[slices] = fa.s[0];
  fa.c[slices] = fa.c[0];

  // Vertex (around i, ring with radius factor rs at height z).
  auto vtx = [&](int i, float rs, float z) { glVertex3f(rs * a.s[i], rs * a.c[i], z); };
  auto smooth_n = [&](int i, float s, float c) { glNormal3f(a.s[i] * s, a.c[i] * s, c); };
  auto flat_n = [&](int i, float s, float c) { glNormal3f(fa.s[i] * s, fa.c[i] * s, c); };

  switch (q->style) {
  case GLU_FILL: {
    int first = 0, last = stacks;
    if (!q->texture) {
      // The caps are triangle fans (with texture coordinates they are quad strips like the rest).
      first = 1;
      last = stacks - 1;
      for (int cap = 0; cap < 2; ++cap) {
        const bool top = cap == 0;
        const int ring_j = top ? 1 : stacks - 1;
        const float rs = b.s[ring_j], z = b.c[ring_j];
        float ns = 0, nc = 0;
        if (normals == GLU_FLAT) {
          ns = fb.s[top ? 1 : stacks];
          nc = fb.c[top ? 1 : stacks];
        } else if (normals == GLU_SMOOTH) {
          ns = nb.s[ring_j];
          nc = nb.c[ring_j];
          const int pole = top ? 0 : stacks;
          // SGI's GLU indexes the slice table with the stack count here.
          const float as = pole <= slices ? a.s[pole] : 0.0f, ac = pole <= slices ? a.c[pole] : 0.0f;
          glNormal3f(as * nb.s[pole], ac * nb.s[pole], nb.c[pole]);
        }
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(0.0f, 0.0f, static_cast<float>(top ? radius : -radius));
        // Top cap outside and bottom cap inside run backwards around z.
        const bool backwards = top == outside;
        for (int k = 0; k <= slices; ++k) {
          const int i = backwards ? slices - k : k;
          if (normals == GLU_SMOOTH) smooth_n(i, ns, nc);
          else if (normals == GLU_FLAT) {
            if (!backwards) flat_n(i, ns, nc);
            else if (i != slices) flat_n(i + 1, ns, nc);
          }
          vtx(i, rs, z);
        }
        glEnd();
      }
    }
    for (int j = first; j < last; ++j) {
      const float z0 = b.c[j], z1 = b.c[j + 1], r0 = b.s[j], r1 = b.s[j + 1];
      float s_hi = 0, c_hi = 0, s_lo = 0, c_lo = 0; // normal factors for the first / second vertex
      if (normals == GLU_FLAT) {
        s_lo = fb.s[j + 1];
        c_lo = fb.c[j + 1];
      } else if (normals == GLU_SMOOTH) {
        const int first_j = outside ? j + 1 : j, second_j = outside ? j : j + 1;
        s_hi = nb.s[first_j];
        c_hi = nb.c[first_j];
        s_lo = nb.s[second_j];
        c_lo = nb.c[second_j];
      }
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (normals == GLU_SMOOTH) smooth_n(i, s_hi, c_hi);
        if (outside) {
          if (q->texture) glTexCoord2f(rev(i, slices), rev(j + 1, stacks));
          vtx(i, r1, z1);
        } else {
          if (q->texture) glTexCoord2f(rev(i, slices), rev(j, stacks));
          vtx(i, r0, z0);
        }
        if (normals == GLU_SMOOTH) smooth_n(i, s_lo, c_lo);
        else if (normals == GLU_FLAT) flat_n(i, s_lo, c_lo);
        if (outside) {
          if (q->texture) glTexCoord2f(rev(i, slices), rev(j, stacks));
          vtx(i, r0, z0);
        } else {
          if (q->texture) glTexCoord2f(rev(i, slices), rev(j + 1, stacks));
          vtx(i, r1, z1);
        }
      }
      glEnd();
    }
    break;
  }
  case GLU_POINT:
    glBegin(GL_POINTS);
    for (int j = 0; j <= stacks; ++j)
      for (int i = 0; i < slices; ++i) {
        if (normals != GLU_NONE) smooth_n(i, nb.s[j], nb.c[j]);
        if (q->texture) glTexCoord2f(rev(i, slices), rev(j, stacks));
        vtx(i, b.s[j], b.c[j]);
      }
    glEnd();
    break;
  case GLU_LINE:
  case GLU_SILHOUETTE:
    for (int j = 1; j < stacks; ++j) {
      glBegin(GL_LINE_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (normals == GLU_FLAT) flat_n(i, nb.s[j], nb.c[j]);
        else if (normals == GLU_SMOOTH) smooth_n(i, nb.s[j], nb.c[j]);
        if (q->texture) glTexCoord2f(rev(i, slices), rev(j, stacks));
        vtx(i, b.s[j], b.c[j]);
      }
      glEnd();
    }
    for (int i = 0; i < slices; ++i) {
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) {
        if (normals == GLU_FLAT) glNormal3f(a.s[i] * fb.s[j], a.c[i] * fb.s[j], fb.c[j]);
        else if (normals == GLU_SMOOTH) glNormal3f(a.s[i] * nb.s[j], a.c[i] * nb.s[j], nb.c[j]);
        if (q->texture) glTexCoord2f(rev(i, slices), rev(j, stacks));
        glVertex3f(a.s[i] * b.s[j], a.c[i] * b.s[j], b.c[j]);
      }
      glEnd();
    }
    break;
  default:
    break;
  }
}

} // namespace

extern "C" {

GLAPI GLUquadric *GLAPIENTRY FIXPIPE_GLU_ENTRY(gluNewQuadric)(void) {
  return new (std::nothrow) GLUquadric();
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluDeleteQuadric)(GLUquadric *quad) { delete quad; }

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluQuadricCallback)(GLUquadric *quad, GLenum which, _GLUfuncptr fn) {
  if (!quad) return;
  if (which != GLU_ERROR) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->error = reinterpret_cast<void(GLAPIENTRY *)(GLenum)>(fn);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluQuadricDrawStyle)(GLUquadric *quad, GLenum draw) {
  if (!quad) return;
  if (draw != GLU_POINT && draw != GLU_LINE && draw != GLU_FILL && draw != GLU_SILHOUETTE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->style = draw;
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluQuadricNormals)(GLUquadric *quad, GLenum normal) {
  if (!quad) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->normals = normal;
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluQuadricOrientation)(GLUquadric *quad, GLenum orientation) {
  if (!quad) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->orientation = orientation;
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluQuadricTexture)(GLUquadric *quad, GLboolean texture) {
  if (quad) quad->texture = texture != GL_FALSE;
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluSphere)(GLUquadric *quad, GLdouble radius, GLint slices, GLint stacks) {
  if (quad) sphere(quad, radius, slices, stacks);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluCylinder)(GLUquadric *quad, GLdouble base, GLdouble top, GLdouble height,
                                                     GLint slices, GLint stacks) {
  if (quad) cylinder(quad, base, top, height, slices, stacks);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluDisk)(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices,
                                                 GLint loops) {
  if (quad) partial_disk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

GLAPI void GLAPIENTRY FIXPIPE_GLU_ENTRY(gluPartialDisk)(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices,
                                                        GLint loops, GLdouble start, GLdouble sweep) {
  if (quad) partial_disk(quad, inner, outer, slices, loops, start, sweep);
}

} // extern "C"
