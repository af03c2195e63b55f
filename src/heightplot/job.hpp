// From options to what is drawn: the dataset, its normals, camera and style. GL-free.
#pragma once

#include "options.hpp"

#include <fixpipe/heightplot.hpp>

namespace fixpipe::heightplot {

struct Job {
    Dataset data{-1, 1, -1, 1, 2, 2};
    std::vector<Vec3> normals;
    Camera camera;
    Style style;
    int width = 640, height = 480;
    double view_aspect = 4.0 / 3.0;
    ViewportMode viewport = ViewportMode::fit;
    bool split_viewports = false;
};

// Samples or loads the data and sets everything up. Throws std::invalid_argument for a problem
// with the options (a bad expression: exit 2), std::runtime_error for one with the input (exit 1).
Job prepare_job(const Options &options);

// The viewports of a job's window: one, or two for split_viewports (stretch left, fit right).
std::vector<Viewport> job_viewports(const Job &job);

// FILE.png -> FILE-0007.png (at least 4 digits, more when frames needs them).
std::string frame_path(const std::string &output, int frame, int frames);

} // namespace fixpipe::heightplot
