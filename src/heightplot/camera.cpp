#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heightplot {
namespace {

double dot(const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3 &a, const Vec3 &b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalized(const Vec3 &v) {
    const double length = std::sqrt(dot(v, v));
    return {v.x / length, v.y / length, v.z / length};
}

} // namespace

Camera default_camera(const Bounds &b, double aspect) {
    const double dx = b.xmax - b.xmin, dy = b.ymax - b.ymin, dz = b.zmax - b.zmin;
    const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);

    // "Slightly larger than the size of the scene's bounding box".
    const double distance = 1.1 * diagonal;
    const double azimuth = -60.0 * std::numbers::pi / 180.0;  // from +x, turning towards -y
    const double elevation = 30.0 * std::numbers::pi / 180.0; // above the xy plane

    Camera cam;
    cam.center = {0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax), 0.5 * (b.zmin + b.zmax)};
    cam.eye = {cam.center.x + distance * std::cos(elevation) * std::cos(azimuth),
               cam.center.y + distance * std::cos(elevation) * std::sin(azimuth),
               cam.center.z + distance * std::sin(elevation)};
    cam.up = {0, 0, 1};

    // Camera basis of gluLookAt: forward f, side s = f x up, true up u = s x f.
    const Vec3 f = normalized({cam.center.x - cam.eye.x, cam.center.y - cam.eye.y, cam.center.z - cam.eye.z});
    const Vec3 s = normalized(cross(f, cam.up));
    const Vec3 u = cross(s, f);

    // Fit the field of view to the eight box corners as seen from the eye (5% margin), and put the
    // near and far planes just outside the box. Every corner is in front of the eye because the eye is
    // farther from the centre than half the diagonal.
    double tan_y = 0, tan_x = 0, nearest = distance, farthest = distance;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p{corner & 1 ? b.xmax : b.xmin, corner & 2 ? b.ymax : b.ymin, corner & 4 ? b.zmax : b.zmin};
        const Vec3 d{p.x - cam.eye.x, p.y - cam.eye.y, p.z - cam.eye.z};
        const double depth = dot(d, f);
        tan_x = std::max(tan_x, std::abs(dot(d, s)) / depth);
        tan_y = std::max(tan_y, std::abs(dot(d, u)) / depth);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    const double half_tan = 1.05 * std::max(tan_y, tan_x / aspect);
    cam.fovy_degrees = 2.0 * std::atan(half_tan) * 180.0 / std::numbers::pi;
    cam.near_plane = 0.9 * nearest;
    cam.far_plane = 1.1 * farthest;
    return cam;
}

} // namespace heightplot
