// The GLUT shapes, drawn in immediate mode from their mathematical definitions. Solid shapes have
// counter-clockwise front faces seen from outside and unit normals, except the teapot, whose front
// faces are clockwise as in classic GLUT. Wire shapes draw the edges of the same faces.
#include "glut_internal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec {
  double x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec unit(Vec a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? (1.0 / l) * a : a;
}
void normal(Vec n) { glNormal3d(n.x, n.y, n.z); }
void vertex(Vec p) { glVertex3d(p.x, p.y, p.z); }

// ---- Sphere, cone, torus, cube --------------------------------------------------------------------------

Vec sphere_point(int slice, int slices, int stack, int stacks) {
  const double theta = 2.0 * kPi * slice / slices, phi = kPi * stack / stacks;
  return {std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi)};
}

void sphere(double radius, int slices, int stacks, bool solid) {
  if (slices < 1 || stacks < 1) return;
  if (solid) {
    for (int i = 0; i < stacks; ++i) {
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= slices; ++j) {
        const Vec a = sphere_point(j, slices, i, stacks), b = sphere_point(j, slices, i + 1, stacks);
        normal(a);
        vertex(radius * a);
        normal(b);
        vertex(radius * b);
      }
      glEnd();
    }
    return;
  }
  for (int i = 1; i < stacks; ++i) {
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < slices; ++j) {
      const Vec a = sphere_point(j, slices, i, stacks);
      normal(a);
      vertex(radius * a);
    }
    glEnd();
  }
  for (int j = 0; j < slices; ++j) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= stacks; ++i) {
      const Vec a = sphere_point(j, slices, i, stacks);
      normal(a);
      vertex(radius * a);
    }
    glEnd();
  }
}

void cone(double base, double height, int slices, int stacks, bool solid) {
  if (slices < 1 || stacks < 1) return;
  const double len = std::sqrt(base * base + height * height);
  const double nxy = len > 0 ? height / len : 0, nz = len > 0 ? base / len : 1;
  auto ring = [&](int j, int i) {
    const double theta = 2.0 * kPi * j / slices, r = base * (1.0 - static_cast<double>(i) / stacks);
    return Vec{r * std::cos(theta), r * std::sin(theta), height * i / stacks};
  };
  auto side_normal = [&](int j) {
    const double theta = 2.0 * kPi * j / slices;
    return Vec{nxy * std::cos(theta), nxy * std::sin(theta), nz};
  };
  if (solid) {
    // Base disk, facing -z.
    glBegin(GL_TRIANGLE_FAN);
    normal({0, 0, -1});
    vertex({0, 0, 0});
    for (int j = slices; j >= 0; --j) vertex(ring(j, 0));
    glEnd();
    for (int i = 0; i < stacks; ++i) {
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= slices; ++j) {
        normal(side_normal(j));
        vertex(ring(j, i + 1));
        vertex(ring(j, i));
      }
      glEnd();
    }
    return;
  }
  for (int i = 0; i < stacks; ++i) {
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < slices; ++j) {
      normal(side_normal(j));
      vertex(ring(j, i));
    }
    glEnd();
  }
  glBegin(GL_LINES);
  for (int j = 0; j < slices; ++j) {
    normal(side_normal(j));
    vertex(ring(j, 0));
    vertex({0, 0, height});
  }
  glEnd();
}

void torus(double inner, double outer, int sides, int rings, bool solid) {
  if (sides < 1 || rings < 1) return;
  auto at = [&](int ring, int side, Vec &n) {
    const double theta = 2.0 * kPi * ring / rings, phi = 2.0 * kPi * side / sides;
    n = {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
    const double d = outer + inner * std::cos(phi);
    return Vec{d * std::cos(theta), d * std::sin(theta), inner * std::sin(phi)};
  };
  Vec n;
  if (solid) {
    for (int i = 0; i < rings; ++i) {
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= sides; ++j) {
        Vec p = at(i, j, n);
        normal(n);
        vertex(p);
        p = at(i + 1, j, n);
        normal(n);
        vertex(p);
      }
      glEnd();
    }
    return;
  }
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < sides; ++j) {
      Vec p = at(i, j, n);
      normal(n);
      vertex(p);
    }
    glEnd();
  }
  for (int j = 0; j < sides; ++j) {
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < rings; ++i) {
      Vec p = at(i, j, n);
      normal(n);
      vertex(p);
    }
    glEnd();
  }
}

void cube(double size, bool solid) {
  const double h = size / 2;
  // Each face: outward normal and four corners, counter-clockwise seen from outside.
  static const int faces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const double corners[6][4][3] = {
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},     {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},     {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}}};
  for (int f = 0; f < 6; ++f) {
    glBegin(solid ? GL_QUADS : GL_LINE_LOOP);
    normal({static_cast<double>(faces[f][0]), static_cast<double>(faces[f][1]), static_cast<double>(faces[f][2])});
    for (int c = 0; c < 4; ++c) vertex({h * corners[f][c][0], h * corners[f][c][1], h * corners[f][c][2]});
    glEnd();
  }
}

// ---- Platonic solids ------------------------------------------------------------------------------------------
// A face is the set of vertices farthest along its normal direction, ordered counter-clockwise
// around that normal.

struct Solid {
  std::vector<Vec> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<Vec> normals;
};

Solid make_solid(const std::vector<Vec> &vertices, const std::vector<Vec> &face_dirs) {
  Solid s;
  s.vertices = vertices;
  for (const Vec &d0 : face_dirs) {
    const Vec d = unit(d0);
    double best = -1e300;
    for (const Vec &v : vertices) best = std::max(best, dot(v, d));
    std::vector<int> face;
    Vec c{0, 0, 0};
    for (std::size_t i = 0; i < vertices.size(); ++i)
      if (dot(vertices[i], d) > best - 1e-9) {
        face.push_back(static_cast<int>(i));
        c = c + vertices[i];
      }
    c = (1.0 / face.size()) * c;
    const Vec u = unit(vertices[static_cast<std::size_t>(face[0])] - c), w = cross(d, u);
    std::sort(face.begin(), face.end(), [&](int a, int b) {
      const Vec pa = vertices[static_cast<std::size_t>(a)] - c, pb = vertices[static_cast<std::size_t>(b)] - c;
      return std::atan2(dot(pa, w), dot(pa, u)) < std::atan2(dot(pb, w), dot(pb, u));
    });
    s.faces.push_back(face);
    s.normals.push_back(d);
  }
  return s;
}

std::vector<Vec> signed_perms(double a, double b, double c, bool cyclic) {
  // All sign choices of (a, b, c) (zeros kept once), in its three cyclic rotations if asked.
  std::vector<Vec> out;
  const int rotations = cyclic ? 3 : 1;
  for (int r = 0; r < rotations; ++r)
    for (int sx = 1; sx >= -1; sx -= 2)
      for (int sy = 1; sy >= -1; sy -= 2)
        for (int sz = 1; sz >= -1; sz -= 2) {
          if ((a == 0 && sx < 0) || (b == 0 && sy < 0) || (c == 0 && sz < 0)) continue;
          const double v[3] = {sx * a, sy * b, sz * c};
          out.push_back({v[(0 + r) % 3], v[(1 + r) % 3], v[(2 + r) % 3]});
        }
  return out;
}

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

const Solid &tetrahedron() {
  static const Solid s = [] {
    const std::vector<Vec> v = {{0, 0, 1},
                                {std::sqrt(8.0 / 9.0), 0, -1.0 / 3.0},
                                {-std::sqrt(2.0 / 9.0), std::sqrt(2.0 / 3.0), -1.0 / 3.0},
                                {-std::sqrt(2.0 / 9.0), -std::sqrt(2.0 / 3.0), -1.0 / 3.0}};
    std::vector<Vec> dirs;
    for (const Vec &p : v) dirs.push_back(-1.0 * p);
    return make_solid(v, dirs);
  }();
  return s;
}

const Solid &octahedron() {
  static const Solid s = make_solid(signed_perms(1, 0, 0, true), signed_perms(1, 1, 1, false));
  return s;
}

const Solid &icosahedron() {
  static const Solid s = [] {
    std::vector<Vec> v;
    for (const Vec &p : signed_perms(0, 1, kPhi, true)) v.push_back(unit(p));
    std::vector<Vec> dirs = signed_perms(1, 1, 1, false);
    // Face centres: the vertices of the dual dodecahedron.
    for (const Vec &p : signed_perms(0, kPhi, 1.0 / kPhi, true)) dirs.push_back(p);
    return make_solid(v, dirs);
  }();
  return s;
}

// Radius sqrt(3), as in GLUT: the cube corners (+-1, +-1, +-1) are vertices.
const Solid &dodecahedron() {
  static const Solid s = [] {
    std::vector<Vec> v = signed_perms(1, 1, 1, false);
    for (const Vec &p : signed_perms(0, 1.0 / kPhi, kPhi, true)) v.push_back(p);
    // Face centres: the vertices of the dual icosahedron.
    return make_solid(v, signed_perms(0, kPhi, 1, true));
  }();
  return s;
}

void draw_solid(const Solid &s, bool solid) {
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const std::vector<int> &face = s.faces[f];
    glBegin(solid ? (face.size() == 3 ? GL_TRIANGLES : GL_TRIANGLE_FAN) : GL_LINE_LOOP);
    normal(s.normals[f]);
    for (int i : face) vertex(s.vertices[static_cast<std::size_t>(i)]);
    glEnd();
  }
}

// ---- Teapot --------------------------------------------------------------------------------------------------
// Martin Newell's teapot (public domain): ten bicubic Bezier patches, each drawn with its mirror
// images. Rows are v, columns u; the first six patches have four-fold symmetry, the last four
// (handle and spout) two-fold.
const float kTeapot[10][16][3] = {
    // rim
    {{1.4f, 0, 2.4f}, {1.4f, -0.784f, 2.4f}, {0.784f, -1.4f, 2.4f}, {0, -1.4f, 2.4f},
     {1.3375f, 0, 2.53125f}, {1.3375f, -0.749f, 2.53125f}, {0.749f, -1.3375f, 2.53125f}, {0, -1.3375f, 2.53125f},
     {1.4375f, 0, 2.53125f}, {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0, -1.4375f, 2.53125f},
     {1.5f, 0, 2.4f}, {1.5f, -0.84f, 2.4f}, {0.84f, -1.5f, 2.4f}, {0, -1.5f, 2.4f}},
    // upper body
    {{1.5f, 0, 2.4f}, {1.5f, -0.84f, 2.4f}, {0.84f, -1.5f, 2.4f}, {0, -1.5f, 2.4f},
     {1.75f, 0, 1.875f}, {1.75f, -0.98f, 1.875f}, {0.98f, -1.75f, 1.875f}, {0, -1.75f, 1.875f},
     {2, 0, 1.35f}, {2, -1.12f, 1.35f}, {1.12f, -2, 1.35f}, {0, -2, 1.35f},
     {2, 0, 0.9f}, {2, -1.12f, 0.9f}, {1.12f, -2, 0.9f}, {0, -2, 0.9f}},
    // lower body
    {{2, 0, 0.9f}, {2, -1.12f, 0.9f}, {1.12f, -2, 0.9f}, {0, -2, 0.9f},
     {2, 0, 0.45f}, {2, -1.12f, 0.45f}, {1.12f, -2, 0.45f}, {0, -2, 0.45f},
     {1.5f, 0, 0.225f}, {1.5f, -0.84f, 0.225f}, {0.84f, -1.5f, 0.225f}, {0, -1.5f, 0.225f},
     {1.5f, 0, 0.15f}, {1.5f, -0.84f, 0.15f}, {0.84f, -1.5f, 0.15f}, {0, -1.5f, 0.15f}},
    // lid, top
    {{0, 0, 3.15f}, {0, 0, 3.15f}, {0, 0, 3.15f}, {0, 0, 3.15f},
     {0.8f, 0, 3.15f}, {0.8f, -0.45f, 3.15f}, {0.45f, -0.8f, 3.15f}, {0, -0.8f, 3.15f},
     {0, 0, 2.85f}, {0, 0, 2.85f}, {0, 0, 2.85f}, {0, 0, 2.85f},
     {0.2f, 0, 2.7f}, {0.2f, -0.112f, 2.7f}, {0.112f, -0.2f, 2.7f}, {0, -0.2f, 2.7f}},
    // lid, lower
    {{0.2f, 0, 2.7f}, {0.2f, -0.112f, 2.7f}, {0.112f, -0.2f, 2.7f}, {0, -0.2f, 2.7f},
     {0.4f, 0, 2.55f}, {0.4f, -0.224f, 2.55f}, {0.224f, -0.4f, 2.55f}, {0, -0.4f, 2.55f},
     {1.3f, 0, 2.55f}, {1.3f, -0.728f, 2.55f}, {0.728f, -1.3f, 2.55f}, {0, -1.3f, 2.55f},
     {1.3f, 0, 2.4f}, {1.3f, -0.728f, 2.4f}, {0.728f, -1.3f, 2.4f}, {0, -1.3f, 2.4f}},
    // bottom
    {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0},
     {1.425f, 0, 0}, {1.425f, 0.798f, 0}, {0.798f, 1.425f, 0}, {0, 1.425f, 0},
     {1.5f, 0, 0.075f}, {1.5f, 0.84f, 0.075f}, {0.84f, 1.5f, 0.075f}, {0, 1.5f, 0.075f},
     {1.5f, 0, 0.15f}, {1.5f, 0.84f, 0.15f}, {0.84f, 1.5f, 0.15f}, {0, 1.5f, 0.15f}},
    // handle, upper
    {{-1.6f, 0, 2.025f}, {-1.6f, -0.3f, 2.025f}, {-1.5f, -0.3f, 2.25f}, {-1.5f, 0, 2.25f},
     {-2.3f, 0, 2.025f}, {-2.3f, -0.3f, 2.025f}, {-2.5f, -0.3f, 2.25f}, {-2.5f, 0, 2.25f},
     {-2.7f, 0, 2.025f}, {-2.7f, -0.3f, 2.025f}, {-3, -0.3f, 2.25f}, {-3, 0, 2.25f},
     {-2.7f, 0, 1.8f}, {-2.7f, -0.3f, 1.8f}, {-3, -0.3f, 1.8f}, {-3, 0, 1.8f}},
    // handle, lower
    {{-2.7f, 0, 1.8f}, {-2.7f, -0.3f, 1.8f}, {-3, -0.3f, 1.8f}, {-3, 0, 1.8f},
     {-2.7f, 0, 1.575f}, {-2.7f, -0.3f, 1.575f}, {-3, -0.3f, 1.35f}, {-3, 0, 1.35f},
     {-2.5f, 0, 1.125f}, {-2.5f, -0.3f, 1.125f}, {-2.65f, -0.3f, 0.9375f}, {-2.65f, 0, 0.9375f},
     {-2, 0, 0.9f}, {-2, -0.3f, 0.9f}, {-1.9f, -0.3f, 0.6f}, {-1.9f, 0, 0.6f}},
    // spout, body
    {{1.7f, 0, 1.425f}, {1.7f, -0.66f, 1.425f}, {1.7f, -0.66f, 0.6f}, {1.7f, 0, 0.6f},
     {2.6f, 0, 1.425f}, {2.6f, -0.66f, 1.425f}, {3.1f, -0.66f, 0.825f}, {3.1f, 0, 0.825f},
     {2.3f, 0, 2.1f}, {2.3f, -0.25f, 2.1f}, {2.4f, -0.25f, 2.025f}, {2.4f, 0, 2.025f},
     {2.7f, 0, 2.4f}, {2.7f, -0.25f, 2.4f}, {3.3f, -0.25f, 2.4f}, {3.3f, 0, 2.4f}},
    // spout, tip
    {{2.7f, 0, 2.4f}, {2.7f, -0.25f, 2.4f}, {3.3f, -0.25f, 2.4f}, {3.3f, 0, 2.4f},
     {2.8f, 0, 2.475f}, {2.8f, -0.25f, 2.475f}, {3.525f, -0.25f, 2.49375f}, {3.525f, 0, 2.49375f},
     {2.9f, 0, 2.475f}, {2.9f, -0.15f, 2.475f}, {3.45f, -0.15f, 2.5125f}, {3.45f, 0, 2.5125f},
     {2.8f, 0, 2.4f}, {2.8f, -0.15f, 2.4f}, {3.2f, -0.15f, 2.4f}, {3.2f, 0, 2.4f}}};

using Patch = std::array<Vec, 16>;

// Mirror image k of base patch b: 0 as given, 1 x mirrored, 2 x and y mirrored, 3 y mirrored.
// A single mirror reverses the columns so that every copy keeps the same orientation.
Patch mirrored(int b, int k) {
  Patch p;
  const double sx = (k == 1 || k == 2) ? -1 : 1, sy = (k == 2 || k == 3) ? -1 : 1;
  const bool reverse = (k == 1 || k == 3);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const float *q = kTeapot[b][r * 4 + (reverse ? 3 - c : c)];
      p[static_cast<std::size_t>(r * 4 + c)] = {sx * q[0], sy * q[1], static_cast<double>(q[2])};
    }
  return p;
}

void bernstein(double t, double b[4], double d[4]) {
  const double s = 1 - t;
  b[0] = s * s * s;
  b[1] = 3 * t * s * s;
  b[2] = 3 * t * t * s;
  b[3] = t * t * t;
  d[0] = -3 * s * s;
  d[1] = 3 * s * s - 6 * t * s;
  d[2] = 6 * t * s - 3 * t * t;
  d[3] = 3 * t * t;
}

void evaluate(const Patch &p, double u, double v, Vec &pos, Vec &du, Vec &dv) {
  double bu[4], du_[4], bv[4], dv_[4];
  bernstein(u, bu, du_);
  bernstein(v, bv, dv_);
  pos = du = dv = {0, 0, 0};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const Vec q = p[static_cast<std::size_t>(r * 4 + c)];
      pos = pos + (bv[r] * bu[c]) * q;
      du = du + (bv[r] * du_[c]) * q;
      dv = dv + (dv_[r] * bu[c]) * q;
    }
}

// Position and unit normal (du x dv, which points out of the teapot) at (u, v). Where a patch
// edge collapses to a point the normal is taken a little way inside the patch.
void surface_point(const Patch &p, double u, double v, Vec &pos, Vec &n) {
  Vec du, dv;
  evaluate(p, u, v, pos, du, dv);
  Vec c = cross(du, dv);
  if (dot(c, c) < 1e-20) {
    Vec ignored;
    evaluate(p, u, v < 0.5 ? v + 1e-3 : v - 1e-3, ignored, du, dv);
    c = cross(du, dv);
  }
  n = unit(c);
}

void teapot(double scale, int grid, bool solid) {
  const GLboolean normalize_was = glIsEnabled(GL_NORMALIZE);
  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
  glScalef(static_cast<float>(0.5 * scale), static_cast<float>(0.5 * scale), static_cast<float>(0.5 * scale));
  glTranslatef(0.0f, 0.0f, -1.5f);
  for (int b = 0; b < 10; ++b) {
    const int copies = b < 6 ? 4 : 2;
    for (int k = 0; k < copies; ++k) {
      const Patch p = mirrored(b, copies == 2 && k == 1 ? 3 : k);
      Vec pos, n;
      if (solid) {
        // Strips along u for each v step: (u, v), (u, v + dv), ... gives clockwise front faces.
        for (int j = 0; j < grid; ++j) {
          const double v0 = static_cast<double>(j) / grid, v1 = static_cast<double>(j + 1) / grid;
          glBegin(GL_QUAD_STRIP);
          for (int i = 0; i <= grid; ++i) {
            const double u = static_cast<double>(i) / grid;
            surface_point(p, u, v0, pos, n);
            normal(n);
            glTexCoord2d(u, v0);
            vertex(pos);
            surface_point(p, u, v1, pos, n);
            normal(n);
            glTexCoord2d(u, v1);
            vertex(pos);
          }
          glEnd();
        }
      } else {
        for (int j = 0; j <= grid; ++j) {
          glBegin(GL_LINE_STRIP);
          for (int i = 0; i <= grid; ++i) {
            surface_point(p, static_cast<double>(i) / grid, static_cast<double>(j) / grid, pos, n);
            normal(n);
            vertex(pos);
          }
          glEnd();
        }
        for (int i = 0; i <= grid; ++i) {
          glBegin(GL_LINE_STRIP);
          for (int j = 0; j <= grid; ++j) {
            surface_point(p, static_cast<double>(i) / grid, static_cast<double>(j) / grid, pos, n);
            normal(n);
            vertex(pos);
          }
          glEnd();
        }
      }
    }
  }
  glPopMatrix();
  if (!normalize_was) glDisable(GL_NORMALIZE);
}

} // namespace

extern "C" {

GLUTAPI void APIENTRY glutWireSphere(GLdouble radius, GLint slices, GLint stacks) { sphere(radius, slices, stacks, false); }
GLUTAPI void APIENTRY glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) { sphere(radius, slices, stacks, true); }
GLUTAPI void APIENTRY glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  cone(base, height, slices, stacks, false);
}
GLUTAPI void APIENTRY glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  cone(base, height, slices, stacks, true);
}
GLUTAPI void APIENTRY glutWireCube(GLdouble size) { cube(size, false); }
GLUTAPI void APIENTRY glutSolidCube(GLdouble size) { cube(size, true); }
GLUTAPI void APIENTRY glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, false);
}
GLUTAPI void APIENTRY glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, true);
}
GLUTAPI void APIENTRY glutWireDodecahedron(void) { draw_solid(dodecahedron(), false); }
GLUTAPI void APIENTRY glutSolidDodecahedron(void) { draw_solid(dodecahedron(), true); }
GLUTAPI void APIENTRY glutWireOctahedron(void) { draw_solid(octahedron(), false); }
GLUTAPI void APIENTRY glutSolidOctahedron(void) { draw_solid(octahedron(), true); }
GLUTAPI void APIENTRY glutWireTetrahedron(void) { draw_solid(tetrahedron(), false); }
GLUTAPI void APIENTRY glutSolidTetrahedron(void) { draw_solid(tetrahedron(), true); }
GLUTAPI void APIENTRY glutWireIcosahedron(void) { draw_solid(icosahedron(), false); }
GLUTAPI void APIENTRY glutSolidIcosahedron(void) { draw_solid(icosahedron(), true); }
GLUTAPI void APIENTRY glutWireTeapot(GLdouble size) { teapot(size, 10, false); }
GLUTAPI void APIENTRY glutSolidTeapot(GLdouble size) { teapot(size, 14, true); }

} // extern "C"
