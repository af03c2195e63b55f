// fixpipe-trace-check: checks a trace file against the documented schema (docs/tracing.md) and
// its invariants, and compares it with the image the traced program wrote.
//
//   fixpipe-trace-check schema TRACE.json|TRACE.html [--png IMAGE.png] [--pixels N] [--min-primitives N]
//       schema of every required field; each pixel's history ends in its "final" colour; with
//       --png, "final" equals the image's pixel (GL window coordinates: row H-1-y of the PNG);
//       --pixels: exactly N traced pixels, each with a non-empty history
//   fixpipe-trace-check coverage IMAGE.png      prints how many pixels differ from pixel (0, 0)
//   fixpipe-trace-check same A.png B.png        exit 0 when the two images are identical
// Exit status: 0 pass, 1 a check failed (the first failure is printed), 2 usage or unreadable file.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

using Json = nlohmann::json;

namespace {

struct Failure {
    std::string what;
};

void require(bool ok, const std::string& what) {
    if (!ok) throw Failure{what};
}

struct Png {
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;
};

Png load_png(const std::string& path) {
    Png p;
    int n = 0;
    unsigned char* d = stbi_load(path.c_str(), &p.w, &p.h, &n, 4);
    if (!d) {
        std::cerr << "fixpipe-trace-check: " << path << ": cannot read the PNG\n";
        std::exit(2);
    }
    p.rgba.assign(d, d + static_cast<std::size_t>(p.w) * p.h * 4);
    stbi_image_free(d);
    return p;
}

Json load_trace(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        std::cerr << "fixpipe-trace-check: " << path << ": cannot open\n";
        std::exit(2);
    }
    std::stringstream s;
    s << f.rdbuf();
    std::string text = s.str();
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".html") == 0) {
        const std::string open = "<script id=\"trace-data\" type=\"application/json\">";
        const std::size_t a = text.find(open);
        const std::size_t b = a == std::string::npos ? a : text.find("</script>", a);
        require(a != std::string::npos && b != std::string::npos, "no trace-data script element in the page");
        text = text.substr(a + open.size(), b - a - open.size());
    }
    try {
        return Json::parse(text);
    } catch (const std::exception& e) {
        throw Failure{std::string("not valid JSON: ") + e.what()};
    }
}

void number_array(const Json& j, std::size_t n, const std::string& where) {
    require(j.is_array() && j.size() == n, where + ": expected an array of " + std::to_string(n) + " numbers");
    for (const Json& v : j) require(v.is_number(), where + ": expected numbers");
}

void color8(const Json& j, const std::string& where) {
    number_array(j, 4, where);
    for (const Json& v : j) require(v.is_number_integer() && v >= 0 && v <= 255, where + ": expected integers 0-255");
}

void check_schema(const Json& t, const Png* png, long long want_pixels, long long min_primitives) {
    require(t.value("format", "") == "fixpipe-trace", "format is not \"fixpipe-trace\"");
    require(t.value("version", 0) == 1, "version is not 1");
    const int w = t.at("framebuffer").at("width"), h = t.at("framebuffer").at("height");
    require(w > 0 && h > 0, "framebuffer size");
    require(t.at("capped").is_boolean(), "capped: expected a boolean");
    require(!t.at("capped").get<bool>() || !t.at("cap_note").get<std::string>().empty(), "a capped trace must say so in cap_note");
    long long primitives = 0, last_id = -1;
    for (const Json& d : t.at("draws")) {
        require(d.at("id").is_number_integer() && d.at("mode").is_string() && d.at("call").is_string(), "draw: id, mode, call");
        for (const Json& p : d.at("primitives")) {
            const std::string where = "primitive " + std::to_string(p.at("id").get<long long>());
            require(p.at("id").get<long long>() > last_id, where + ": ids must increase");
            last_id = p.at("id");
            const std::string kind = p.at("kind");
            const std::size_t n = kind == "triangle" ? 3 : kind == "line" ? 2 : kind == "point" ? 1 : 0;
            require(n > 0, where + ": kind must be triangle, line or point");
            require(p.at("vertices").size() == n, where + ": wrong number of vertices");
            for (const Json& v : p.at("vertices")) {
                number_array(v.at("object"), 4, where + " object");
                number_array(v.at("eye"), 4, where + " eye");
                number_array(v.at("clip"), 4, where + " clip");
                if (!v.at("window").is_null()) {
                    number_array(v.at("ndc"), 3, where + " ndc");
                    number_array(v.at("window"), 3, where + " window");
                    number_array(v.at("window_fixed"), 2, where + " window_fixed");
                }
            }
            require(p.at("provoking").is_number_integer() && p.at("provoking") < static_cast<int>(n), where + ": provoking");
            require(p.at("culled").is_boolean(), where + ": culled");
            ++primitives;
        }
    }
    require(primitives >= min_primitives, "only " + std::to_string(primitives) + " primitives recorded");
    const Json& pixels = t.at("pixels");
    if (want_pixels >= 0) require(static_cast<long long>(pixels.size()) == want_pixels, "wrong number of traced pixels");
    for (const Json& p : pixels) {
        const int x = p.at("x"), y = p.at("y");
        const std::string where = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
        const Json& hist = p.at("history");
        if (want_pixels >= 0) require(!hist.empty(), where + ": empty history");
        for (const Json& e : hist) {
            require(e.at("draw").is_number_integer() && e.at("primitive").is_number_integer(), where + ": draw, primitive");
            color8(e.at("color_before"), where + " color_before");
            color8(e.at("color_after"), where + " color_after");
            require(e.contains("event") || (e.at("tests").is_object() && e.at("depth").is_number()),
                    where + ": a fragment needs tests and depth");
        }
        if (x >= w || y >= h) continue;
        color8(p.at("final"), where + " final");
        if (!hist.empty() && !p.at("capped").get<bool>())
            require(hist.back().at("color_after") == p.at("final"), where + ": the history does not end in the final colour");
        if (png) {
            require(png->w == w && png->h == h, "the PNG's size is not the framebuffer's");
            const unsigned char* q = &png->rgba[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4];
            // RGB only: programs may write RGB files (alpha 255 there).
            for (int c = 0; c < 3; ++c)
                require(p.at("final")[c] == q[c], where + ": final colour differs from the program's image");
        }
    }
    for (const Json& f : t.at("frames")) {
        require(f.at("primitive").is_number_integer(), "frame: primitive");
        require(f.at("image").get<std::string>().rfind("data:image/png;base64,", 0) == 0, "frame: PNG data URI");
    }
    require(t.at("stage_images").is_object(), "stage_images");
    for (const char* s : {"color", "primitive_id", "overdraw", "wireframe", "removed"})
        require(t.at("stage_images").contains(s), std::string("stage image '") + s + "' missing");
}

int usage() {
    std::cerr << "usage: fixpipe-trace-check schema TRACE [--png IMAGE] [--pixels N] [--min-primitives N]\n"
                 "       fixpipe-trace-check coverage IMAGE.png\n"
                 "       fixpipe-trace-check same A.png B.png\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) return usage();
    const std::string cmd = argv[1];
    try {
        if (cmd == "coverage") {
            const Png p = load_png(argv[2]);
            long long n = 0;
            for (std::size_t i = 0; i < p.rgba.size(); i += 4)
                for (int c = 0; c < 3; ++c)
                    if (p.rgba[i + c] != p.rgba[c]) {
                        ++n;
                        break;
                    }
            std::cout << n << "\n";
            return 0;
        }
        if (cmd == "same") {
            if (argc != 4) return usage();
            const Png a = load_png(argv[2]), b = load_png(argv[3]);
            require(a.w == b.w && a.h == b.h && a.rgba == b.rgba, std::string(argv[2]) + " and " + argv[3] + " differ");
            return 0;
        }
        if (cmd != "schema") return usage();
        Png png;
        bool have_png = false;
        long long want_pixels = -1, min_primitives = 1;
        for (int i = 3; i < argc; ++i) {
            const std::string a = argv[i];
            if (i + 1 >= argc) return usage();
            if (a == "--png") {
                png = load_png(argv[++i]);
                have_png = true;
            } else if (a == "--pixels") {
                want_pixels = std::stoll(argv[++i]);
            } else if (a == "--min-primitives") {
                min_primitives = std::stoll(argv[++i]);
            } else {
                return usage();
            }
        }
        check_schema(load_trace(argv[2]), have_png ? &png : nullptr, want_pixels, min_primitives);
        std::cout << argv[2] << ": OK\n";
        return 0;
    } catch (const Failure& f) {
        std::cerr << argv[2] << ": " << f.what << "\n";
        return 1;
    } catch (const nlohmann::json::exception& e) {
        std::cerr << argv[2] << ": schema: " << e.what() << "\n";
        return 1;
    }
}
