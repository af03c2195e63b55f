#include "draw.hpp"

#include <GL/gl.h>
#include <GL/glu.h>

namespace heightplot {

void apply_camera(const Camera &camera, int width, int height) {
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(camera.fovy_degrees, static_cast<double>(width) / height, camera.near_plane, camera.far_plane);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(camera.eye.x, camera.eye.y, camera.eye.z, camera.center.x, camera.center.y, camera.center.z,
              camera.up.x, camera.up.y, camera.up.z);
}

void draw_domain_grid(const UniformGrid &grid, const Rgb &colour) {
    glColor3f(colour.r, colour.g, colour.b);
    glBegin(GL_LINES);
    for (int i = 0; i < grid.nx(); ++i) {
        glVertex3d(grid.x(i), grid.ymin(), 0.0);
        glVertex3d(grid.x(i), grid.ymax(), 0.0);
    }
    for (int j = 0; j < grid.ny(); ++j) {
        glVertex3d(grid.xmin(), grid.y(j), 0.0);
        glVertex3d(grid.xmax(), grid.y(j), 0.0);
    }
    glEnd();
}

void draw_height_plot(const UniformGrid &grid, const Rgb &colour) {
    glColor3f(colour.r, colour.g, colour.b);
    glBegin(GL_QUADS);
    for (int j = 0; j + 1 < grid.ny(); ++j) {
        for (int i = 0; i + 1 < grid.nx(); ++i) {
            glVertex3d(grid.x(i), grid.y(j), grid.z(i, j));
            glVertex3d(grid.x(i + 1), grid.y(j), grid.z(i + 1, j));
            glVertex3d(grid.x(i + 1), grid.y(j + 1), grid.z(i + 1, j + 1));
            glVertex3d(grid.x(i), grid.y(j + 1), grid.z(i, j + 1));
        }
    }
    glEnd();
}

void draw_scene(const UniformGrid &grid, const Camera &camera, const SceneStyle &style, int width, int height) {
    glClearColor(style.background.r, style.background.g, style.background.b, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    apply_camera(camera, width, height);
    if (style.draw_grid)
        draw_domain_grid(grid, style.grid);
    draw_height_plot(grid, style.plot);
}

} // namespace heightplot
