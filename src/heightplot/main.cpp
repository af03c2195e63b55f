// heightplot: the height plots of chapter 2, rendered off-screen through the GL C API to PNG files.
// Exit codes: 0 success, 1 runtime error, 2 usage error. No partial output file is ever left behind:
// every PNG is written to a temporary file and renamed into place.
#include "job.hpp"
#include "offscreen.hpp"
#include "options.hpp"
#include "png_writer.hpp"

#include <GL/gl.h>
#include <fixpipe/trace.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace hp = fixpipe::heightplot;

namespace {

std::string program = "heightplot";

hp::Image render(hp::OffscreenContext &context, const hp::Job &job, const hp::Camera &camera) {
    const hp::Rgba &bg = job.style.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const hp::Viewport &vp : hp::job_viewports(job))
        hp::draw_plot(job.data, job.normals, camera, job.style, vp, job.view_aspect);
    return context.finish_and_read();
}

// Refuse an impossible destination before spending time on rendering.
void check_destination(const std::string &output) {
    const std::filesystem::path out(output);
    const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
    if (!std::filesystem::is_directory(folder))
        throw std::runtime_error(output + ": the folder '" + folder.string() + "' does not exist");
    if (std::filesystem::is_directory(out))
        throw std::runtime_error(output + ": is a folder");
}

void progress(int done, int total) {
    const int width = 40, filled = total ? done * width / total : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/" << total << " frames"
              << std::flush;
}

// --frames: the frames of [first, last) spread over worker processes (each with its own context),
// which report every finished frame through a pipe.
int render_frames(const hp::Options &o, const hp::Job &job) {
    const int first = o.frame_range ? o.frame_range->first : 0;
    const int last = o.frame_range ? o.frame_range->second : o.frames;
    const int count = last - first;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int workers = std::clamp(o.jobs > 0 ? o.jobs : static_cast<int>(cores), 1, count);
    int fds[2];
    if (::pipe(fds) != 0)
        throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    std::cout.flush();
    std::cerr.flush();
    std::vector<pid_t> children;
    for (int w = 0; w < workers; ++w) {
        const pid_t pid = ::fork();
        if (pid < 0)
            throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
        if (pid == 0) {
            ::close(fds[0]);
            int status = 0;
            try {
                hp::OffscreenContext context(job.width, job.height);
                for (int k = first + w; k < last; k += workers) {
                    const hp::Camera cam = hp::orbit(job.camera, o.orbit_degrees * k / o.frames);
                    hp::write_png_atomically(render(context, job, cam), hp::frame_path(o.output, k, o.frames), o.keep_alpha);
                    const char tick = 1;
                    if (::write(fds[1], &tick, 1) != 1)
                        break;
                }
            } catch (const std::exception &e) {
                std::cerr << "\n" << program << ": " << e.what() << "\n";
                status = 1;
            }
            ::close(fds[1]);
            std::_Exit(status);
        }
        children.push_back(pid);
    }
    ::close(fds[1]);
    const bool tty = ::isatty(2);
    int done = 0;
    if (tty)
        progress(0, count);
    char buf[256];
    while (true) {
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        done += static_cast<int>(n);
        if (tty)
            progress(done, count);
    }
    ::close(fds[0]);
    if (tty)
        std::cerr << "\n";
    int failed = 0;
    for (pid_t pid : children) {
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            ++failed;
    }
    if (failed || done != count) {
        std::cerr << program << ": " << count - done << " of " << count << " frames were not written\n";
        return 1;
    }
    return 0;
}

int run(const hp::Options &o) {
    const hp::Job job = hp::prepare_job(o);
    if (o.frames > 0) {
        check_destination(hp::frame_path(o.output, 0, o.frames));
        return render_frames(o, job);
    }
    check_destination(o.output);
    hp::OffscreenContext context(job.width, job.height);
    if (!o.tracing()) {
        hp::write_png_atomically(render(context, job, job.camera), o.output, o.keep_alpha);
        return 0;
    }
    // --trace / --step: the pipeline tracer of fixpipe, around exactly this one image.
    fixpipe::trace::Session trace(hp::trace_spec(o));
    if (!trace.active())
        throw std::runtime_error("--trace: " + trace.message());
    const hp::Image image = render(context, job, job.camera);
    if (!trace.finish())
        throw std::runtime_error("--trace: " + trace.message());
    hp::write_png_atomically(image, o.output, o.keep_alpha);
    return 0;
}

// --figures DIR: heightplot --figure N -o DIR/figure-N.png [the other options] for every figure.
int run_figures(int argc, char **argv, const std::string &dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
        throw std::runtime_error(dir + ": cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
    std::vector<std::string> rest;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--figures") {
            ++k;
            continue;
        }
        if (a.rfind("--figures=", 0) == 0)
            continue;
        rest.push_back(a);
    }
    for (const std::string &f : hp::figure_names()) {
        std::vector<std::string> args{argv[0], "--figure", f};
        args.insert(args.end(), rest.begin(), rest.end());
        args.push_back("-o");
        args.push_back((std::filesystem::path(dir) / ("figure-" + f + ".png")).string());
        std::vector<const char *> cargs;
        for (const auto &a : args)
            cargs.push_back(a.c_str());
        const auto parsed = hp::parse_command_line(static_cast<int>(cargs.size()), cargs.data(), std::cout, std::cerr);
        if (!parsed.options)
            return parsed.exit_code;
        if (const int rc = run(*parsed.options); rc != 0)
            return rc;
        std::cout << args.back() << "\n";
    }
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    if (argc > 0 && argv[0])
        program = std::filesystem::path(argv[0]).filename().string();
    const auto parsed = hp::parse_command_line(argc, argv, std::cout, std::cerr);
    if (!parsed.options)
        return parsed.exit_code;
    const hp::Options &opt = *parsed.options;
    try {
        if (!opt.figures_dir.empty())
            return run_figures(argc, argv, opt.figures_dir);
        return run(opt);
    } catch (const std::bad_alloc &) {
        std::cerr << program << ": not enough memory (a " << opt.width << "x" << opt.height << " image, " << opt.nx << "x"
                  << opt.ny << " samples)\n";
        return 1;
    } catch (const std::invalid_argument &e) {
        std::cerr << program << ": " << e.what() << "\nRun '" << program << " --help' for the options.\n";
        return 2;
    } catch (const std::exception &e) {
        std::cerr << program << ": " << e.what() << "\n";
        return 1;
    }
}
