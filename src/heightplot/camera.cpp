#include <fixpipe/heightplot.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fixpipe::heightplot {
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

void fit_to_bounds(Camera &camera, const Bounds &b, double aspect, bool fit_fov, bool fit_planes) {
    const double ex = camera.center.x - camera.eye.x, ey = camera.center.y - camera.eye.y, ez = camera.center.z - camera.eye.z;
    const double dist = std::sqrt(ex * ex + ey * ey + ez * ez);
    // Camera basis of gluLookAt: forward f, side s = f x up, true up u = s x f.
    const Vec3 f = normalized({camera.center.x - camera.eye.x, camera.center.y - camera.eye.y, camera.center.z - camera.eye.z});
    const Vec3 s = normalized(cross(f, camera.up));
    const Vec3 u = cross(s, f);

    // Fit the field of view to the eight box corners as seen from the eye (5% margin), and put the
    // near and far planes just outside the box. Every corner is in front of the eye because the eye is
    // farther from the centre than half the diagonal.
    double tan_y = 0, tan_x = 0, nearest = dist, farthest = dist;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p{corner & 1 ? b.xmax : b.xmin, corner & 2 ? b.ymax : b.ymin, corner & 4 ? b.zmax : b.zmin};
        const Vec3 d{p.x - camera.eye.x, p.y - camera.eye.y, p.z - camera.eye.z};
        const double depth = dot(d, f);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
        if (depth <= 1e-9 * dist)
            continue; // behind a user-placed eye: cannot be fitted
        tan_x = std::max(tan_x, std::abs(dot(d, s)) / depth);
        tan_y = std::max(tan_y, std::abs(dot(d, u)) / depth);
    }
    if (fit_fov) {
        const double half_tan = 1.05 * std::max(tan_y, tan_x / aspect);
        camera.fovy_degrees = std::min(170.0, 2.0 * std::atan(half_tan) * 180.0 / std::numbers::pi);
    }
    if (fit_planes) {
        camera.near_plane = std::max(0.9 * nearest, 1e-3 * dist);
        camera.far_plane = std::max(1.1 * farthest, 2 * camera.near_plane);
    }
}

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

    fit_to_bounds(cam, b, aspect, true, true);
    return cam;
}

Camera orbit(const Camera &camera, double degrees) {
    // Rodrigues' rotation of (eye - centre) about the unit up axis.
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    const Vec3 k = normalized(camera.up);
    const Vec3 v{camera.eye.x - camera.center.x, camera.eye.y - camera.center.y, camera.eye.z - camera.center.z};
    const Vec3 kv = cross(k, v);
    const double kd = dot(k, v) * (1 - c);
    Camera out = camera;
    out.eye = {camera.center.x + v.x * c + kv.x * s + k.x * kd, camera.center.y + v.y * c + kv.y * s + k.y * kd,
               camera.center.z + v.z * c + kv.z * s + k.z * kd};
    return out;
}

Viewport compute_viewport(ViewportMode mode, double view_aspect, int wx, int wy, int ww, int wh) {
    if (mode == ViewportMode::stretch || !(view_aspect > 0))
        return {wx, wy, ww, wh};
    // The largest rectangle of the view aspect inside ww x wh, centred.
    int w = ww, h = static_cast<int>(std::lround(ww / view_aspect));
    if (h > wh) {
        h = wh;
        w = static_cast<int>(std::lround(wh * view_aspect));
    }
    w = std::clamp(w, 1, ww);
    h = std::clamp(h, 1, wh);
    return {wx + (ww - w) / 2, wy + (wh - h) / 2, w, h};
}

} // namespace fixpipe::heightplot
