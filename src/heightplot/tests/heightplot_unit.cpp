// Unit tests of heightplot's GL-free parts: dataset, sampling, camera, options, PNG output.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "camera.hpp"
#include "dataset.hpp"
#include "options.hpp"
#include "png_writer.hpp"
#include "sampler.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

using namespace heightplot;

TEST_CASE("uniform grid: sample positions hit both ends exactly, bad shapes are refused") {
    const UniformGrid g(-1, 1, -2, 3, 30, 11);
    CHECK(g.x(0) == -1.0);
    CHECK(g.x(29) == 1.0);
    CHECK(g.y(0) == -2.0);
    CHECK(g.y(10) == 3.0);
    CHECK(g.y(5) == doctest::Approx(0.5).epsilon(1e-15)); // -2 + 5 * 5/10
    CHECK_THROWS_AS(UniformGrid(-1, 1, -1, 1, 1, 5), std::invalid_argument);
    CHECK_THROWS_AS(UniformGrid(1, 1, -1, 1, 5, 5), std::invalid_argument);
    CHECK_THROWS_AS(UniformGrid(0, NAN, -1, 1, 5, 5), std::invalid_argument);
}

TEST_CASE("sampling the Gaussian of Figure 2.1") {
    const UniformGrid g = sample_uniform(gaussian, -1, 1, -1, 1, 30, 30);
    CHECK(g.z(0, 0) == std::exp(-2.0));
    CHECK(g.z(29, 0) == std::exp(-2.0));
    CHECK(g.z(0, 29) == std::exp(-2.0));
    CHECK(g.z(7, 19) == std::exp(-(g.x(7) * g.x(7) + g.y(19) * g.y(19))));
    const Bounds b = g.bounds(false);
    CHECK(b.zmin == std::exp(-2.0));
    // 30 samples: no sample at the origin; the highest are the four around it, at x, y = +-1/29.
    // (Approx: the sample positions -1 + 28/29 are rounded doubles, not exactly -1/29.)
    CHECK(b.zmax == doctest::Approx(std::exp(-2.0 / (29.0 * 29.0))).epsilon(1e-12));
    CHECK(g.bounds(true).zmin == 0.0);
}

TEST_CASE("default camera: up is +z, the eye is 1.1 diagonals away, the whole box is in view") {
    const Bounds b{-1, 1, -1, 1, 0, 1};
    for (double aspect : {640.0 / 480.0, 1.0, 0.5, 3.0}) {
        CAPTURE(aspect);
        const Camera c = default_camera(b, aspect);
        CHECK(c.up.z == 1.0);
        CHECK(c.center.x == 0.0);
        CHECK(c.center.y == 0.0);
        CHECK(c.center.z == 0.5);
        const double ex = c.eye.x - c.center.x, ey = c.eye.y - c.center.y, ez = c.eye.z - c.center.z;
        CHECK(std::sqrt(ex * ex + ey * ey + ez * ez) == doctest::Approx(1.1 * 3.0));
        CHECK(ez > 0); // looking down at the plot
        CHECK(c.near_plane > 0);

        // Project every corner as gluLookAt + gluPerspective would; all must land inside [-1, 1]^2 and
        // between the near and far planes, and at least one must be near the border (a tight fit).
        const double fx = -ex, fy = -ey, fz = -ez, fl = std::sqrt(fx * fx + fy * fy + fz * fz);
        const double f[3] = {fx / fl, fy / fl, fz / fl};
        double s[3] = {f[1] * 1 - f[2] * 0, f[2] * 0 - f[0] * 1, f[0] * 0 - f[1] * 0}; // f x up
        const double sl = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (double &v : s)
            v /= sl;
        const double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
        const double t = std::tan(c.fovy_degrees * std::numbers::pi / 360.0);
        double widest = 0;
        for (int k = 0; k < 8; ++k) {
            const double p[3] = {k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : 0.0};
            const double d[3] = {p[0] - c.eye.x, p[1] - c.eye.y, p[2] - c.eye.z};
            const double depth = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
            const double xn = (d[0] * s[0] + d[1] * s[1] + d[2] * s[2]) / (depth * t * aspect);
            const double yn = (d[0] * u[0] + d[1] * u[1] + d[2] * u[2]) / (depth * t);
            CHECK(std::abs(xn) <= 1.0);
            CHECK(std::abs(yn) <= 1.0);
            CHECK(depth > c.near_plane);
            CHECK(depth < c.far_plane);
            widest = std::max({widest, std::abs(xn), std::abs(yn)});
        }
        CHECK(widest == doctest::Approx(1.0 / 1.05)); // the 5% margin of camera.cpp
    }
}

TEST_CASE("--size parsing") {
    CHECK(parse_size("640x480") == std::pair{640, 480});
    CHECK(parse_size("1x16384") == std::pair{1, 16384});
    for (const char *bad : {"", "x", "640", "640x", "x480", "0x10", "10x0", "16385x1", "-1x5", "+1x5", "1x2x3",
                            "64 x64", "64x64 ", "0x10x", "99999999999x1"}) {
        CAPTURE(bad);
        CHECK_FALSE(parse_size(bad).has_value());
    }
}

TEST_CASE("command line: exit codes and messages") {
    auto parse = [](std::initializer_list<const char *> args, std::string &out, std::string &err) {
        std::vector<const char *> argv{"heightplot"};
        argv.insert(argv.end(), args);
        std::ostringstream o, e;
        const ParseOutcome r = parse_command_line(static_cast<int>(argv.size()), argv.data(), o, e);
        out = o.str();
        err = e.str();
        return r;
    };
    std::string out, err;
    ParseOutcome r = parse({"-o", "a.png", "--size", "32x24"}, out, err);
    REQUIRE(r.options.has_value());
    CHECK(r.options->output == "a.png");
    CHECK(r.options->width == 32);
    CHECK(r.options->height == 24);
    r = parse({"--output", "b.png"}, out, err);
    REQUIRE(r.options.has_value());
    CHECK(r.options->width == 640);
    CHECK(r.options->height == 480);
    r = parse({"--size", "32x"}, out, err);
    CHECK_FALSE(r.options.has_value());
    CHECK(r.exit_code == 2);
    r = parse({"-o", "a.png", "--size", "32x"}, out, err);
    CHECK(r.exit_code == 2);
    CHECK(err.find("heightplot: --size: expected WxH") == 0);
    r = parse({"--help"}, out, err);
    CHECK_FALSE(r.options.has_value());
    CHECK(r.exit_code == 0);
    CHECK(out.find("--size") != std::string::npos);
}

TEST_CASE("PNG output: exact pixels, alpha dropped, atomic replacement, no file on error") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("heightplot-unit-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    Image img;
    img.width = 3;
    img.height = 2;
    img.rgba = {255, 0, 0, 0, 0, 255, 0, 10, 0, 0, 255, 20, 1, 2, 3, 30, 4, 5, 6, 40, 7, 8, 9, 255};
    const std::string path = (dir / "x.png").string();
    write_png_atomically(img, path);
    write_png_atomically(img, path); // replacing works too
    int w = 0, h = 0, n = 0;
    unsigned char *px = stbi_load(path.c_str(), &w, &h, &n, 0);
    REQUIRE(px != nullptr);
    CHECK(w == 3);
    CHECK(h == 2);
    CHECK(n == 3);
    const unsigned char expected[18] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    for (int i = 0; i < 18; ++i) {
        CAPTURE(i);
        CHECK(px[i] == expected[i]);
    }
    stbi_image_free(px);
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);

    CHECK_THROWS_WITH_AS(write_png_atomically(img, (dir / "missing" / "y.png").string()),
                         doctest::Contains("missing/y.png"), std::runtime_error);
    Image bad = img;
    bad.rgba.pop_back();
    CHECK_THROWS_AS(write_png_atomically(bad, (dir / "z.png").string()), std::runtime_error);
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
    std::filesystem::remove_all(dir);
}
