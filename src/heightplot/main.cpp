// heightplot (minimal): the book's Figure 2.1, rendered off-screen through the GL C API to a PNG.
// Exit codes: 0 success, 1 runtime error, 2 usage error. No output file is left behind on error.
#include "camera.hpp"
#include "draw.hpp"
#include "offscreen.hpp"
#include "options.hpp"
#include "png_writer.hpp"
#include "sampler.hpp"

#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <stdexcept>

namespace {

std::string program_name(int argc, char **argv) {
    return argc > 0 && argv[0] ? std::filesystem::path(argv[0]).filename().string() : "heightplot";
}

} // namespace

int main(int argc, char **argv) {
    const auto parsed = heightplot::parse_command_line(argc, argv, std::cout, std::cerr);
    if (!parsed.options)
        return parsed.exit_code;
    const heightplot::Options &opt = *parsed.options;
    try {
        // Refuse an impossible destination before spending time on rendering.
        const std::filesystem::path out(opt.output);
        const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
        if (!std::filesystem::is_directory(folder))
            throw std::runtime_error(opt.output + ": the folder '" + folder.string() + "' does not exist");
        if (std::filesystem::is_directory(out))
            throw std::runtime_error(opt.output + ": is a folder");

        // Figure 2.1: f(x, y) = exp(-(x^2 + y^2)) on [-1, 1]^2 with 30 x 30 samples.
        const heightplot::UniformGrid grid = heightplot::sample_uniform(heightplot::gaussian, -1, 1, -1, 1, 30, 30);
        const heightplot::SceneStyle style;
        const heightplot::Camera camera = heightplot::default_camera(
            grid.bounds(style.draw_grid), static_cast<double>(opt.width) / opt.height);

        heightplot::OffscreenContext context(opt.width, opt.height);
        heightplot::draw_scene(grid, camera, style, opt.width, opt.height);
        heightplot::write_png_atomically(context.finish_and_read(), opt.output);
    } catch (const std::bad_alloc &) {
        std::cerr << program_name(argc, argv) << ": not enough memory for a " << opt.width << "x" << opt.height
                  << " image\n";
        return 1;
    } catch (const std::exception &e) {
        std::cerr << program_name(argc, argv) << ": " << e.what() << "\n";
        return 1;
    }
    return 0;
}
