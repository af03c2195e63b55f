#include "options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <ostream>

namespace fixpipe::heightplot {
namespace {

std::optional<int> parse_int(std::string_view text, int lo, int hi) {
    if (text.empty() || text.size() > 9)
        return std::nullopt;
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
        return std::nullopt;
    return value;
}

std::optional<double> parse_double(std::string_view text) {
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    double v = 0;
    if (text.empty())
        return std::nullopt;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

[[noreturn]] void bad(const std::string &option, const std::string &what) { throw CLI::ValidationError(option, what); }

} // namespace

std::optional<std::pair<int, int>> parse_size(const std::string &text) {
    const auto x = text.find('x');
    if (x == std::string::npos)
        return std::nullopt;
    const auto w = parse_int(std::string_view(text).substr(0, x), 1, max_image_side);
    const auto h = parse_int(std::string_view(text).substr(x + 1), 1, max_image_side);
    if (!w || !h)
        return std::nullopt;
    return std::pair{*w, *h};
}

std::optional<std::vector<double>> parse_numbers(const std::string &text, std::size_t n, std::size_t n_alt) {
    std::vector<double> v;
    std::size_t k = 0;
    while (true) {
        const std::size_t comma = text.find(',', k);
        const auto d = parse_double(std::string_view(text).substr(k, comma == std::string::npos ? std::string::npos : comma - k));
        if (!d)
            return std::nullopt;
        v.push_back(*d);
        if (comma == std::string::npos)
            break;
        k = comma + 1;
    }
    if (v.size() != n && !(n_alt > 0 && v.size() == n_alt))
        return std::nullopt;
    return v;
}

std::optional<Rgba> parse_background(const std::string &text) {
    if (text == "black")
        return Rgba{0, 0, 0, 0};
    if (text == "white")
        return Rgba{1, 1, 1, 0};
    if (text.size() == 7 && text[0] == '#') {
        unsigned rgb = 0;
        const auto [end, ec] = std::from_chars(text.data() + 1, text.data() + 7, rgb, 16);
        if (ec == std::errc() && end == text.data() + 7)
            return Rgba{static_cast<float>((rgb >> 16) & 255) / 255.0f, static_cast<float>((rgb >> 8) & 255) / 255.0f,
                        static_cast<float>(rgb & 255) / 255.0f, 0};
    }
    return std::nullopt;
}

const std::vector<std::string> &figure_names() {
    static const std::vector<std::string> names{"2.1", "2.2", "2.3a", "2.3b", "2.5", "2.6",
                                                "2.7a", "2.7b", "2.7c", "2.8", "2.11"};
    return names;
}

std::vector<std::string> figure_arguments(const std::string &f) {
    // Figures 2.1/2.2: the Gaussian, flat shaded, over its red sample grid, 30 x 30 and 10 x 10.
    if (f == "2.1") return {"--function", "gaussian", "--samples", "30", "--shading", "flat", "--grid"};
    if (f == "2.2") return {"--function", "gaussian", "--samples", "10", "--shading", "flat", "--grid"};
    // Figure 2.3: sin(1/(x^2+y^2)) on 100 x 100 samples, uniform (a) and denser towards the origin (b).
    if (f == "2.3a") return {"--function", "ripple", "--samples", "100", "--shading", "flat", "--grid"};
    if (f == "2.3b") return {"--function", "ripple", "--samples", "100", "--sampling", "radial:0,0", "--shading", "flat", "--grid"};
    // Figure 2.5: Figure 2.1's dataset, Gouraud shaded with the analytic normals of equation 2.6.
    if (f == "2.5") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud", "--normals", "analytic", "--grid"};
    // Figure 2.6(b): a checkerboard luminance texture, GL_REPEAT, GL_MODULATE, texcoords in [0, 2].
    if (f == "2.6") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud", "--texture", "checker:8",
                            "--texscale", "2", "--texenv", "modulate"};
    // Figure 2.7: (a) the grid alone, (b) the opaque plot, (c) the plot blended over the grid with
    // sf = 0.7, df = 1 - sf, on black; Figure 2.8: the same on white.
    if (f == "2.7a") return {"--function", "gaussian", "--samples", "30", "--grid", "--no-plot"};
    if (f == "2.7b") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud"};
    if (f == "2.7c") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud", "--grid", "--alpha", "0.7",
                             "--blend", "over", "--background", "black"};
    if (f == "2.8") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud", "--grid", "--alpha", "0.7",
                            "--blend", "over", "--background", "white"};
    // Figure 2.11: a 4:3 view area on two square screen areas: stretched (left) and fitted (right).
    if (f == "2.11") return {"--function", "gaussian", "--samples", "30", "--shading", "gouraud", "--grid", "--size", "640x320",
                             "--aspect", "1.3333333333333333", "--split-viewports"};
    return {};
}

ParseOutcome parse_command_line(int argc, const char *const *argv, std::ostream &out, std::ostream &err) {
    const std::string program =
        argc > 0 && argv[0] ? std::filesystem::path(argv[0]).filename().string() : std::string("heightplot");

    // Expand --figure N: its options first, then the user's.
    std::vector<std::string> args;
    std::string figure;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--figure" && k + 1 < argc)
            figure = argv[k + 1];
        else if (a.rfind("--figure=", 0) == 0)
            figure = a.substr(9);
    }
    if (!figure.empty()) {
        args = figure_arguments(figure);
        if (args.empty()) {
            std::string list;
            for (const auto &n : figure_names())
                list += (list.empty() ? "" : ", ") + n;
            err << program << ": --figure: unknown figure '" << figure << "' (known: " << list << ")\nRun '" << program
                << " --help' for the options.\n";
            return {std::nullopt, 2};
        }
    }
    // (the user's arguments, in their order, after the figure's)
    {
        std::vector<std::string> user(argv + 1, argv + argc);
        args = figure.empty() ? std::vector<std::string>{} : figure_arguments(figure);
        args.insert(args.end(), user.begin(), user.end());
    }

    CLI::App app("Renders the height plot z = f(x, y) of chapter 2 (a function or a data file) to a PNG file, "
                 "through the OpenGL 1.x C API.",
                 program);
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.get_formatter()->column_width(34);
    Options o;
    std::string size = "640x480", samples = "30", sampling = "uniform", shading = "flat", normals, color = "0.3,0.8,0.37",
                colormap, texenv = "modulate", blend = "over", background = "black", eye, center, up, light = "-1,-1,2,0",
                viewport = "fit", frame_range, domain, nan = "skip";
    bool grid = false, no_plot = false, no_lighting = false;
    double alpha = 1, ambient = 0.2, specular = 0, shininess = 32;

    app.add_option("-o,--output", o.output, "PNG file to write (replaced atomically); with --frames, FILE-NNNN.png");
    app.add_option("--size", size, "Image size in pixels, WxH (each 1.." + std::to_string(max_image_side) + ")")->capture_default_str();
    app.add_option("--figure", o.figure, "Reproduce a figure of chapter 2: 2.1 2.2 2.3a 2.3b 2.5 2.6 2.7a 2.7b 2.7c 2.8 2.11 "
                                        "(other options override its settings)");
    app.add_option("--figures", o.figures_dir, "Write every figure as DIR/figure-<n>.png");
    app.add_option("--function", o.function, "gaussian, ripple, saddle, sinc, peaks, paraboloid, or an expression in x and y "
                                            "(muparser syntax)")->capture_default_str();
    app.add_option("--data", o.data, "Height matrix: CSV/TSV/whitespace text, PGM (P2/P5), grey PNG or .npy");
    app.add_option("--domain", domain, "xmin:xmax:ymin:ymax (default -1:1:-1:1)");
    app.add_option("--nan", nan, "NaN samples in --data: skip (leave holes) or error")->capture_default_str();
    app.add_option("--zscale", o.zscale, "Multiply the heights by S")->capture_default_str();
    app.add_option("--samples", samples, "Samples NX[xNY] for --function")->capture_default_str();
    app.add_option("--sampling", sampling, "uniform or radial[:FX,FY] (denser towards the focus, Figure 2.3b)")->capture_default_str();
    app.add_option("--shading", shading, "flat or gouraud")->capture_default_str();
    app.add_option("--normals", normals, "analytic, average (eq. 2.7) or area (eq. 2.8); default analytic for a function, "
                                        "average for --data");
    app.add_flag("--no-lighting", no_lighting, "Draw in the plain colour, unlit");
    app.add_option("--color", color, "Plot colour R,G,B[,A] in [0,1]")->capture_default_str();
    app.add_option("--colormap", colormap, "Colour by height: viridis, magma, coolwarm, gray, rainbow");
    app.add_option("--texture", o.texture, "checker[:N] or a grey PNG/PGM (power-of-two sides)");
    app.add_option("--texscale", o.style.texscale, "Texture coordinates run over [0, S] across the domain")->capture_default_str();
    app.add_option("--texenv", texenv, "modulate, replace, decal or blend")->capture_default_str();
    app.add_flag("--grid", grid, "Draw the sample domain, framed in red, under the plot");
    app.add_flag("--no-plot", no_plot, "Leave the plot out (with --grid: Figure 2.7a)");
    app.add_option("--alpha", alpha, "Plot opacity in [0,1]; below 1 the plot is blended")->capture_default_str();
    app.add_option("--blend", blend, "over (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) or additive (SRC_ALPHA, ONE)")->capture_default_str();
    app.add_option("--background", background, "black, white or #RRGGBB")->capture_default_str();
    app.add_option("--eye", eye, "Camera position X,Y,Z (default: beyond the bounding box)");
    app.add_option("--center", center, "Point looked at X,Y,Z (default: the scene's centre)");
    app.add_option("--up", up, "Up vector X,Y,Z (default 0,0,1)");
    app.add_option("--fov", o.fov, "Vertical field of view in degrees (default: fits the scene)");
    app.add_option("--near", o.near_plane, "Near plane distance");
    app.add_option("--far", o.far_plane, "Far plane distance");
    app.add_flag("--ortho", o.ortho, "Orthographic projection (glOrtho) instead of perspective");
    app.add_option("--light", light, "Light GL_POSITION X,Y,Z,W in scene coordinates (W = 0: directional)")->capture_default_str();
    app.add_option("--ambient", ambient, "Ambient light level (GL_LIGHT_MODEL_AMBIENT)")->capture_default_str();
    app.add_option("--specular", specular, "Material specular level")->capture_default_str();
    app.add_option("--shininess", shininess, "Specular exponent 0..128")->capture_default_str();
    app.add_option("--viewport", viewport, "fit (centred, aspect-preserving) or stretch, for --aspect")->capture_default_str();
    app.add_option("--aspect", o.aspect, "Aspect ratio of the view area (default: the image's)");
    app.add_flag("--split-viewports", o.split_viewports, "Left half stretched, right half fitted (Figure 2.11)");
    app.add_option("--frames", o.frames, "Render N frames of a camera orbit (FILE-NNNN.png)");
    app.add_option("--orbit", o.orbit_degrees, "Degrees turned over the N frames")->capture_default_str();
    app.add_option("--frame-range", frame_range, "Only frames A..B-1 (A:B), for splitting a job across machines");
    app.add_option("--jobs", o.jobs, "Worker processes for --frames (default: all cores)");
    app.add_flag("--keep-alpha", o.keep_alpha, "Write RGBA (untouched pixels transparent) instead of RGB");
    app.add_option("--trace", o.trace, "Trace the pipeline into FILE.json, FILE.html (a stepper) or FILE.txt, or give a "
                                       "FIXPIPE_TRACE spec (out=FILE;pixel=X,Y;...); fixpipe only");
    app.add_option("--trace-pixel", o.trace_pixels, "With --trace: record the history of pixel X,Y (GL window "
                                                    "coordinates, origin bottom-left); repeatable");
    app.add_option("--trace-limit", o.trace_limit, "With --trace: record at most N primitives (default 1000)");
    app.add_option("--step", o.step, "Draw only the first K primitives (step through the picture being built)");
    app.add_option("--step-fragments", o.step_fragments, "Let only the first K fragments through");

    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
        const auto wh = parse_size(size);
        if (!wh)
            bad("--size", "expected WxH with 1 <= W, H <= " + std::to_string(max_image_side) + ", got '" + size + "'");
        o.width = wh->first;
        o.height = wh->second;
        if (o.figures_dir.empty() && o.output.empty())
            bad("--output", o.output.empty() && app.count("--output") ? "the file name is empty"
                                                                       : "an output file (-o FILE.png) is required");
        if (!o.figures_dir.empty() && !o.output.empty())
            bad("--figures", "writes DIR/figure-<n>.png: do not give -o as well");

        if (!o.data.empty() && app.count("--function") && figure.empty())
            bad("--data", "give either --function or --data, not both");
        if (!domain.empty()) {
            std::vector<double> v;
            std::size_t k = 0;
            for (int n = 0; n < 4; ++n) {
                const std::size_t c = domain.find(':', k);
                const auto d = parse_double(std::string_view(domain).substr(k, c == std::string::npos ? std::string::npos : c - k));
                if (!d || (n < 3 && c == std::string::npos) || (n == 3 && c != std::string::npos))
                    bad("--domain", "expected xmin:xmax:ymin:ymax, got '" + domain + "'");
                v.push_back(*d);
                k = c + 1;
            }
            if (!(v[0] < v[1] && v[2] < v[3]))
                bad("--domain", "needs xmin < xmax and ymin < ymax, got '" + domain + "'");
            o.domain = {v[0], v[1], v[2], v[3]};
        }
        if (nan == "skip") o.nan = NanPolicy::skip;
        else if (nan == "error") o.nan = NanPolicy::error;
        else bad("--nan", "expected skip or error, got '" + nan + "'");
        if (!std::isfinite(o.zscale) || o.zscale == 0)
            bad("--zscale", "must be finite and non-zero");
        {
            const auto xpos = samples.find('x');
            const auto a = parse_int(std::string_view(samples).substr(0, xpos), 2, static_cast<int>(max_samples_per_axis));
            const auto b = xpos == std::string::npos ? a
                                                     : parse_int(std::string_view(samples).substr(xpos + 1), 2,
                                                                 static_cast<int>(max_samples_per_axis));
            if (!a || !b)
                bad("--samples", "expected NX or NXxNY with 2 <= N <= " + std::to_string(max_samples_per_axis) + ", got '" +
                                     samples + "'");
            if (static_cast<long long>(*a) * *b > max_samples_total)
                bad("--samples", samples + " is more than " + std::to_string(max_samples_total) + " samples");
            o.nx = *a;
            o.ny = *b;
        }
        if (sampling == "uniform") {
            o.radial = false;
        } else if (sampling == "radial") {
            o.radial = true;
        } else if (sampling.rfind("radial:", 0) == 0) {
            const auto f = parse_numbers(sampling.substr(7), 2);
            if (!f)
                bad("--sampling", "expected radial:FX,FY, got '" + sampling + "'");
            o.radial = true;
            o.focus_x = (*f)[0];
            o.focus_y = (*f)[1];
        } else {
            bad("--sampling", "expected uniform or radial[:FX,FY], got '" + sampling + "'");
        }
        if (shading == "flat") o.style.shading = Shading::flat;
        else if (shading == "gouraud" || shading == "smooth") o.style.shading = Shading::gouraud;
        else bad("--shading", "expected flat or gouraud, got '" + shading + "'");
        if (!normals.empty()) {
            if (normals == "analytic") o.normals = NormalMethod::analytic;
            else if (normals == "average") o.normals = NormalMethod::average;
            else if (normals == "area") o.normals = NormalMethod::area;
            else bad("--normals", "expected analytic, average or area, got '" + normals + "'");
        }
        o.style.lighting = !no_lighting;
        {
            const auto c = parse_numbers(color, 3, 4);
            if (!c || std::any_of(c->begin(), c->end(), [](double v) { return v < 0 || v > 1; }))
                bad("--color", "expected R,G,B or R,G,B,A in [0,1], got '" + color + "'");
            o.style.color = {static_cast<float>((*c)[0]), static_cast<float>((*c)[1]), static_cast<float>((*c)[2]),
                             c->size() == 4 ? static_cast<float>((*c)[3]) : 1.0f};
        }
        if (app.count("--alpha")) {
            if (!(alpha >= 0 && alpha <= 1))
                bad("--alpha", "must be in [0,1]");
            o.style.color.a = static_cast<float>(alpha);
        }
        if (!colormap.empty()) {
            o.style.colormap = colormap_from_name(colormap);
            if (!o.style.colormap)
                bad("--colormap", "expected viridis, magma, coolwarm, gray or rainbow, got '" + colormap + "'");
        }
        if (!(o.style.texscale > 0) || !std::isfinite(o.style.texscale))
            bad("--texscale", "must be positive");
        if (texenv == "modulate") o.style.texenv = TexEnv::modulate;
        else if (texenv == "replace") o.style.texenv = TexEnv::replace;
        else if (texenv == "decal") o.style.texenv = TexEnv::decal;
        else if (texenv == "blend") o.style.texenv = TexEnv::blend;
        else bad("--texenv", "expected modulate, replace, decal or blend, got '" + texenv + "'");
        if (o.texture.rfind("checker", 0) == 0 && (o.texture == "checker" || o.texture[7] == ':')) {
            if (o.texture.size() > 8 && !parse_int(std::string_view(o.texture).substr(8), 1, 256))
                bad("--texture", "expected checker:N with 1 <= N <= 256, got '" + o.texture + "'");
        }
        o.style.draw_grid = grid;
        o.style.draw_plot = !no_plot;
        if (blend == "over") o.style.blend = Blend::over;
        else if (blend == "additive") o.style.blend = Blend::additive;
        else bad("--blend", "expected over or additive, got '" + blend + "'");
        const auto bg = parse_background(background);
        if (!bg)
            bad("--background", "expected black, white or #RRGGBB, got '" + background + "'");
        o.style.background = *bg;
        auto vec3 = [&](const std::string &text, const char *name) -> std::optional<Vec3> {
            if (text.empty())
                return std::nullopt;
            const auto v = parse_numbers(text, 3);
            if (!v)
                bad(name, "expected X,Y,Z, got '" + text + "'");
            return Vec3{(*v)[0], (*v)[1], (*v)[2]};
        };
        o.eye = vec3(eye, "--eye");
        o.center = vec3(center, "--center");
        o.up = vec3(up, "--up");
        if (o.up && o.up->x == 0 && o.up->y == 0 && o.up->z == 0)
            bad("--up", "must not be the zero vector");
        if (o.fov && !(*o.fov > 0 && *o.fov < 180))
            bad("--fov", "must be between 0 and 180 degrees");
        if (o.near_plane && !(*o.near_plane > 0 && std::isfinite(*o.near_plane)))
            bad("--near", "must be positive");
        if (o.far_plane && !(*o.far_plane > (o.near_plane ? *o.near_plane : 0) && std::isfinite(*o.far_plane)))
            bad("--far", "must be beyond the near plane");
        {
            const auto l = parse_numbers(light, 4);
            if (!l)
                bad("--light", "expected X,Y,Z,W, got '" + light + "'");
            for (int k = 0; k < 4; ++k)
                o.style.light[static_cast<std::size_t>(k)] = static_cast<float>((*l)[static_cast<std::size_t>(k)]);
        }
        if (!(ambient >= 0 && ambient <= 1)) bad("--ambient", "must be in [0,1]");
        if (!(specular >= 0 && specular <= 1)) bad("--specular", "must be in [0,1]");
        if (!(shininess >= 0 && shininess <= 128)) bad("--shininess", "must be in [0,128]");
        o.style.ambient = static_cast<float>(ambient);
        o.style.specular = static_cast<float>(specular);
        o.style.shininess = static_cast<float>(shininess);
        if (viewport == "fit") o.viewport = ViewportMode::fit;
        else if (viewport == "stretch") o.viewport = ViewportMode::stretch;
        else bad("--viewport", "expected fit or stretch, got '" + viewport + "'");
        if (o.aspect && !(*o.aspect > 0 && std::isfinite(*o.aspect)))
            bad("--aspect", "must be positive");
        if (!std::isfinite(o.orbit_degrees))
            bad("--orbit", "must be a finite number of degrees");
        if ((app.count("--frames") && o.frames == 0) || o.frames < 0 || o.frames > max_frames)
            bad("--frames", "must be 1.." + std::to_string(max_frames));
        if (!frame_range.empty()) {
            const auto colon = frame_range.find(':');
            const auto a = colon == std::string::npos ? std::nullopt : parse_int(std::string_view(frame_range).substr(0, colon), 0, max_frames);
            const auto b = colon == std::string::npos ? std::nullopt : parse_int(std::string_view(frame_range).substr(colon + 1), 0, max_frames);
            if (!a || !b || !(*a < *b))
                bad("--frame-range", "expected A:B with 0 <= A < B, got '" + frame_range + "'");
            if (o.frames == 0)
                bad("--frame-range", "needs --frames N");
            if (*b > o.frames)
                bad("--frame-range", "B = " + std::to_string(*b) + " is beyond --frames " + std::to_string(o.frames));
            o.frame_range = std::pair{*a, *b};
        }
        if (o.jobs < 0 || o.jobs > 1024)
            bad("--jobs", "must be 1..1024");
        if (o.frames > 0 && !o.figures_dir.empty())
            bad("--frames", "cannot be combined with --figures");
        for (const std::string &p : o.trace_pixels) {
            const auto xy = parse_numbers(p, 2);
            if (!xy || (*xy)[0] < 0 || (*xy)[1] < 0 || (*xy)[0] != std::floor((*xy)[0]) || (*xy)[1] != std::floor((*xy)[1]))
                bad("--trace-pixel", "expected X,Y with non-negative integers, got '" + p + "'");
        }
        if (!o.trace_pixels.empty() && o.trace.empty())
            bad("--trace-pixel", "needs --trace FILE");
        if (o.trace_limit < 0)
            bad("--trace-limit", "must be positive");
        if (app.count("--step") && o.step < 0)
            bad("--step", "must be 0 or more primitives");
        if (app.count("--step-fragments") && o.step_fragments < 0)
            bad("--step-fragments", "must be 0 or more fragments");
        if (o.tracing() && (o.frames > 0 || !o.figures_dir.empty()))
            bad(o.trace.empty() ? "--step" : "--trace", "traces one image: cannot be combined with --frames or --figures");
    } catch (const CLI::CallForHelp &e) {
        app.exit(e, out, err);
        return {std::nullopt, 0};
    } catch (const CLI::ParseError &e) {
        err << program << ": " << e.what() << "\nRun '" << program << " --help' for the options.\n";
        return {std::nullopt, 2};
    }
    return {o, 0};
}

std::string trace_spec(const Options &o) {
    if (!o.tracing())
        return "";
    std::string spec;
    if (!o.trace.empty())
        spec = o.trace.find('=') == std::string::npos ? "out=" + o.trace : o.trace;
    for (const std::string &p : o.trace_pixels)
        spec += ";pixel=" + p;
    if (o.trace_limit > 0)
        spec += ";limit=" + std::to_string(o.trace_limit);
    if (o.step >= 0)
        spec += ";step=" + std::to_string(o.step);
    if (o.step_fragments >= 0)
        spec += ";step_fragments=" + std::to_string(o.step_fragments);
    return spec;
}

} // namespace fixpipe::heightplot
