// The viewing parameters of chapter 2, section 2.6: extrinsic (eye, centre, up; gluLookAt) and
// intrinsic (field of view, aspect, near and far; gluPerspective). GL-free: draw.cpp applies them.
#pragma once

#include "dataset.hpp"

namespace heightplot {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

struct Camera {
    Vec3 eye, center, up;
    double fovy_degrees = 45;
    double near_plane = 0.1, far_plane = 10;
};

// The book's default camera: centre = the centre of the scene's bounding box, up = +z, the eye at a
// distance from the centre a little larger than the box's diagonal, looking down at the scene from
// the front-right at an elevation of 30 degrees. The field of view just keeps the whole box inside
// a viewport of the given aspect ratio (width / height); near and far enclose the box.
Camera default_camera(const Bounds &scene, double aspect);

} // namespace heightplot
