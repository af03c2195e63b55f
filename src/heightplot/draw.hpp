// Mapping and rendering (chapter 2, sections 2.3-2.6): turns a dataset into GL primitives through the
// public OpenGL 1.x / GLU C API only, into whatever context is current.
#pragma once

#include "camera.hpp"
#include "dataset.hpp"

namespace heightplot {

struct Rgb {
    float r = 0, g = 0, b = 0;
};

struct SceneStyle {
    Rgb plot{0.3f, 0.8f, 0.37f}; // the book's green (section 2.3)
    Rgb grid{1.0f, 0.0f, 0.0f};  // the sample domain, framed in red under the plot
    Rgb background{0.0f, 0.0f, 0.0f};
    bool draw_grid = true;
};

// glViewport + gluPerspective + gluLookAt for a width x height viewport.
void apply_camera(const Camera &camera, int width, int height);

// The sample domain at z = 0 as GL_LINES: one line per sample column and row, the outermost ones
// framing the domain.
void draw_domain_grid(const UniformGrid &grid, const Rgb &colour);

// One GL_QUADS quad per grid cell, counter-clockwise seen from +z, in a single colour (unlit).
void draw_height_plot(const UniformGrid &grid, const Rgb &colour);

// Clears colour and depth, enables the depth test, sets the camera and draws grid and plot.
void draw_scene(const UniformGrid &grid, const Camera &camera, const SceneStyle &style, int width, int height);

} // namespace heightplot
