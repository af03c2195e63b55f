#include "job.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace fixpipe::heightplot {

Job prepare_job(const Options &o) {
    Job job;
    job.width = o.width;
    job.height = o.height;
    job.style = o.style;
    job.viewport = o.viewport;
    job.split_viewports = o.split_viewports;

    std::optional<Function> fn;
    if (!o.data.empty()) {
        job.data = load_data(o.data, o.domain, o.nan);
        if (o.zscale != 1)
            for (int j = 0; j < job.data.ny(); ++j)
                for (int i = 0; i < job.data.nx(); ++i)
                    job.data.set_z(i, j, job.data.z(i, j) * o.zscale);
    } else {
        fn = builtin_function(o.function);
        if (!fn)
            fn = expression_function(o.function); // throws std::invalid_argument
        if (o.zscale != 1) {
            Function scaled = *fn;
            const double s = o.zscale;
            scaled.f = [f = fn->f, s](double x, double y) { return s * f(x, y); };
            if (fn->gradient)
                scaled.gradient = [g = fn->gradient, s](double x, double y) {
                    const auto v = g(x, y);
                    return std::array<double, 2>{s * v[0], s * v[1]};
                };
            fn = scaled;
        }
        const Domain &d = o.domain;
        job.data = o.radial ? sample_radial(fn->f, d.xmin, d.xmax, d.ymin, d.ymax, o.nx, o.ny, o.focus_x, o.focus_y)
                            : sample_uniform(fn->f, d.xmin, d.xmax, d.ymin, d.ymax, o.nx, o.ny);
        for (int j = 0; j < job.data.ny(); ++j)
            for (int i = 0; i < job.data.nx(); ++i) {
                const double z = job.data.z(i, j);
                if (std::isinf(z) || (std::isnan(z) && o.nan == NanPolicy::error))
                    throw std::runtime_error("--function " + o.function + ": the value at (" + std::to_string(job.data.x(i)) +
                                             ", " + std::to_string(job.data.y(j)) + ") is " + (std::isnan(z) ? "NaN" : "infinite") +
                                             (std::isnan(z) ? " (--nan skip leaves a hole there)" : ""));
                if (std::isinf(z))
                    job.data.set_z(i, j, std::numeric_limits<double>::quiet_NaN());
            }
    }
    if (job.style.lighting) {
        const NormalMethod m = o.normals ? *o.normals : (fn ? NormalMethod::analytic : NormalMethod::average);
        job.normals = vertex_normals(job.data, m, fn ? &*fn : nullptr);
    }
    if (!o.texture.empty()) {
        if (o.texture == "checker")
            job.style.texture = checker_texture(8);
        else if (o.texture.rfind("checker:", 0) == 0)
            job.style.texture = checker_texture(std::stoi(o.texture.substr(8)));
        else
            job.style.texture = load_texture(o.texture);
    }

    const double window_aspect =
        o.split_viewports ? static_cast<double>(o.width / 2) / o.height : static_cast<double>(o.width) / o.height;
    job.view_aspect = o.aspect ? *o.aspect : window_aspect;
    const Bounds b = job.data.bounds(o.style.draw_grid);
    job.camera = default_camera(b, job.view_aspect);
    if (o.eye) job.camera.eye = *o.eye;
    if (o.center) job.camera.center = *o.center;
    if (o.up) job.camera.up = *o.up;
    if (o.eye || o.center || o.up)
        fit_to_bounds(job.camera, b, job.view_aspect, !o.fov, true);
    if (o.fov) job.camera.fovy_degrees = *o.fov;
    if (o.near_plane) job.camera.near_plane = *o.near_plane;
    if (o.far_plane) job.camera.far_plane = *o.far_plane;
    if (!(job.camera.far_plane > job.camera.near_plane))
        throw std::invalid_argument("--near/--far: the far plane must be beyond the near plane");
    job.camera.orthographic = o.ortho;
    const double ex = job.camera.center.x - job.camera.eye.x, ey = job.camera.center.y - job.camera.eye.y,
                 ez = job.camera.center.z - job.camera.eye.z;
    const double ux = job.camera.up.x, uy = job.camera.up.y, uz = job.camera.up.z;
    const double cx = ey * uz - ez * uy, cy = ez * ux - ex * uz, cz = ex * uy - ey * ux;
    if (ex * ex + ey * ey + ez * ez == 0)
        throw std::invalid_argument("--eye/--center: the eye is at the centre");
    if (cx * cx + cy * cy + cz * cz == 0)
        throw std::invalid_argument("--up: parallel to the viewing direction");
    return job;
}

std::vector<Viewport> job_viewports(const Job &job) {
    if (!job.split_viewports)
        return {compute_viewport(job.viewport, job.view_aspect, 0, 0, job.width, job.height)};
    const int left = job.width / 2;
    return {compute_viewport(ViewportMode::stretch, job.view_aspect, 0, 0, left, job.height),
            compute_viewport(ViewportMode::fit, job.view_aspect, left, 0, job.width - left, job.height)};
}

std::string frame_path(const std::string &output, int frame, int frames) {
    const std::filesystem::path p(output);
    std::string digits = std::to_string(frame);
    const std::size_t width = std::max<std::size_t>(4, std::to_string(std::max(0, frames - 1)).size());
    if (digits.size() < width)
        digits.insert(0, width - digits.size(), '0');
    std::string name = p.stem().string();
    name.append("-").append(digits).append(p.has_extension() ? p.extension().string() : std::string(".png"));
    return (p.parent_path() / name).string();
}

} // namespace fixpipe::heightplot
