// Mapping and rendering (chapter 2, sections 2.3-2.6) through the public OpenGL 1.x / GLU C API only.
#include <fixpipe/heightplot.hpp>

#include <GL/gl.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>

namespace fixpipe::heightplot {
namespace {

void apply_camera(const Camera &camera, const Viewport &vp, double aspect) {
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (camera.orthographic) {
        // The view area the perspective camera would have at the centre's distance.
        const double dx = camera.center.x - camera.eye.x, dy = camera.center.y - camera.eye.y,
                     dz = camera.center.z - camera.eye.z;
        const double half_h =
            std::sqrt(dx * dx + dy * dy + dz * dz) * std::tan(camera.fovy_degrees * 3.14159265358979323846 / 360.0);
        glOrtho(-half_h * aspect, half_h * aspect, -half_h, half_h, camera.near_plane, camera.far_plane);
    } else {
        gluPerspective(camera.fovy_degrees, aspect, camera.near_plane, camera.far_plane);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(camera.eye.x, camera.eye.y, camera.eye.z, camera.center.x, camera.center.y, camera.center.z,
              camera.up.x, camera.up.y, camera.up.z);
}

// The sample domain as GL_LINES at z = plane: one line per sample column and row, the outermost
// ones framing the domain.
void draw_domain_grid(const Dataset &d, const Rgba &c, double plane) {
    glColor4f(c.r, c.g, c.b, c.a);
    glBegin(GL_LINES);
    for (int i = 0; i < d.nx(); ++i) {
        glVertex3d(d.x(i), d.ymin(), plane);
        glVertex3d(d.x(i), d.ymax(), plane);
    }
    for (int j = 0; j < d.ny(); ++j) {
        glVertex3d(d.xmin(), d.y(j), plane);
        glVertex3d(d.xmax(), d.y(j), plane);
    }
    glEnd();
}

GLenum gl_texenv(TexEnv e) {
    switch (e) {
    case TexEnv::replace: return GL_REPLACE;
    case TexEnv::decal: return GL_DECAL;
    case TexEnv::blend: return GL_BLEND;
    case TexEnv::modulate: break;
    }
    return GL_MODULATE;
}

} // namespace

void draw_plot(const Dataset &d, const std::vector<Vec3> &normals, const Camera &camera, const Style &style,
               const Viewport &viewport, double view_aspect) {
    apply_camera(camera, viewport, view_aspect);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glShadeModel(GL_SMOOTH);

    const Bounds b = d.bounds(false);
    if (style.draw_grid)
        draw_domain_grid(d, style.grid_color, std::min(0.0, b.zmin)); // under the plot
    if (!style.draw_plot)
        return;

    const bool lit = style.lighting && normals.size() == d.values().size();
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, style.light.data()); // scene coordinates: after gluLookAt
        const GLfloat ambient[4] = {style.ambient, style.ambient, style.ambient, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
        const GLfloat specular[4] = {style.specular, style.specular, style.specular, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::clamp(style.shininess, 0.0f, 128.0f));
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    glShadeModel(style.shading == Shading::flat ? GL_FLAT : GL_SMOOTH);

    GLuint texture = 0;
    if (style.texture) {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, style.texture->width, style.texture->height, 0, GL_LUMINANCE,
                     GL_UNSIGNED_BYTE, style.texture->texels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(gl_texenv(style.texenv)));
        glEnable(GL_TEXTURE_2D);
    }
    if (style.color.a < 1.0f) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, style.blend == Blend::over ? GL_ONE_MINUS_SRC_ALPHA : GL_ONE);
    }

    const double zrange = b.zmax - b.zmin;
    const double sx = style.texscale / (d.xmax() - d.xmin()), sy = style.texscale / (d.ymax() - d.ymin());
    glColor4f(style.color.r, style.color.g, style.color.b, style.color.a);
    glBegin(GL_QUADS);
    for (int j = 0; j + 1 < d.ny(); ++j) {
        for (int i = 0; i + 1 < d.nx(); ++i) {
            Vec3 face = quad_normal_raw(d, i, j);
            const double len = std::sqrt(face.x * face.x + face.y * face.y + face.z * face.z);
            if (!(len > 0) || !std::isfinite(len))
                continue; // a NaN corner: the quad is a hole
            face = {face.x / len, face.y / len, face.z / len};
            for (const auto &[ci, cj] : {std::pair{i, j}, std::pair{i + 1, j}, std::pair{i + 1, j + 1}, std::pair{i, j + 1}}) {
                const double z = d.z(ci, cj);
                if (style.colormap) {
                    const Rgba c = colormap_color(*style.colormap, zrange > 0 ? (z - b.zmin) / zrange : 0.5);
                    glColor4f(c.r, c.g, c.b, style.color.a);
                }
                if (lit) {
                    const Vec3 &n = style.shading == Shading::flat
                                        ? face
                                        : normals[static_cast<std::size_t>(cj) * static_cast<std::size_t>(d.nx()) +
                                                  static_cast<std::size_t>(ci)];
                    glNormal3d(n.x, n.y, n.z);
                }
                if (style.texture)
                    glTexCoord2d((d.x(ci) - d.xmin()) * sx, (d.y(cj) - d.ymin()) * sy);
                glVertex3d(d.x(ci), d.y(cj), z);
            }
        }
    }
    glEnd();

    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    if (texture) {
        glDisable(GL_TEXTURE_2D);
        glDeleteTextures(1, &texture);
    }
}

void draw_scene(const Dataset &d, const std::vector<Vec3> &normals, const Camera &camera, const Style &style,
                int width, int height) {
    glClearColor(style.background.r, style.background.g, style.background.b, style.background.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_plot(d, normals, camera, style, Viewport{0, 0, width, height}, static_cast<double>(width) / height);
}

} // namespace fixpipe::heightplot
