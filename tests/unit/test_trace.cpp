// The pipeline tracer (src/trace, docs/tracing.md): what it records must be what the pipeline
// used, the pixel history must end in the framebuffer's value, and step mode must stop the picture.
#include <doctest/doctest.h>

#include <GL/gl.h>
#include <fixpipe/trace.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "trace/trace_config.hpp"

using fixpipe::test::OffscreenContext;
using Json = nlohmann::json;

namespace {

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("fixpipe-trace-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::string read_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

Json read_json(const std::string& path) { return Json::parse(read_file(path)); }

void triangle(float z, float r, float g, float b, float a = 1.0f) {
    glColor4f(r, g, b, a);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.9f, -0.9f, z);
    glVertex3f(0.9f, -0.9f, z);
    glVertex3f(0.0f, 0.9f, z);
    glEnd();
}

// Two overlapping triangles with the depth test: red in front, then green behind it.
void two_triangles() {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    triangle(0.0f, 1, 0, 0);
    triangle(0.5f, 0, 1, 0);
}

// Window coordinates exactly as the viewport transform computes them for a 64x64 viewport:
// x_w = x * (1/w) * 32 + 32, and the top-down y the rasterizer snaps: y * (1/w) * -32 + 32.
float window_x(float x) { return x * 1.0f * 32.0f + 32.0f; }
float window_row_y(float y) { return y * 1.0f * -32.0f + 32.0f; }
long long snapped(float v) { return static_cast<long long>(std::nearbyint((v - 0.5f) * 256.0f)); }

}  // namespace

TEST_CASE("trace: FIXPIPE_TRACE specs parse, and bad ones say what is wrong") {
    using namespace fixpipe::trace;
    TraceConfig c;
    std::string e;
    REQUIRE(parse_trace_config("out=t.html;pixel=320,240;pixel=1,2;draws=3-5;limit=7;step=9", c, e));
    CHECK(c.out == "t.html");
    CHECK(c.format == OutputFormat::Html);
    REQUIRE(c.pixels.size() == 2);
    CHECK(c.pixels[0].x == 320);
    CHECK(c.pixels[0].y == 240);
    CHECK(c.first_draw == 3);
    CHECK(c.last_draw == 5);
    CHECK(c.limit == 7);
    CHECK(c.step == 9);
    REQUIRE(parse_trace_config("trace.txt", c, e));
    CHECK(c.format == OutputFormat::Text);
    REQUIRE(parse_trace_config("out=a.json;draws=2-", c, e));
    CHECK(c.first_draw == 2);
    CHECK(c.last_draw > 1000000);
    REQUIRE(parse_trace_config("step=3", c, e));  // step mode alone: no file
    CHECK(c.out.empty());

    CHECK_FALSE(parse_trace_config("out=t.pdf", c, e));
    CHECK(e.find("must end in .json, .html or .txt") != std::string::npos);
    CHECK_FALSE(parse_trace_config("out=t.json;pixel=3", c, e));
    CHECK(e.find("pixel=X,Y") != std::string::npos);
    CHECK_FALSE(parse_trace_config("out=t.json;colour=red", c, e));
    CHECK(e.find("unknown key 'colour'") != std::string::npos);
    CHECK_FALSE(parse_trace_config("pixel=1,1", c, e));
    CHECK(e.find("no output file") != std::string::npos);
    CHECK_FALSE(parse_trace_config("out=t.json;limit=0", c, e));
    CHECK_FALSE(parse_trace_config("out=t.json;draws=5-2", c, e));
}

TEST_CASE("trace: entry points refuse misuse with the GL errors and change nothing") {
    CHECK(glTraceBeginFIXPIPE("out=x.json") == GL_FALSE);  // no context
    CHECK(std::string(glTraceMessageFIXPIPE()) == "no current context");
    OffscreenContext c(16, 16);
    CHECK(glTraceBeginFIXPIPE("out=x.pdf") == GL_FALSE);
    CHECK(glGetError() == GL_INVALID_VALUE);
    CHECK(glTraceBeginFIXPIPE(nullptr) == GL_FALSE);
    CHECK(glGetError() == GL_INVALID_VALUE);
    CHECK(glTraceEndFIXPIPE() == GL_FALSE);  // nothing was started
    CHECK(std::string(glTraceMessageFIXPIPE()) == "not tracing");
    glBegin(GL_POINTS);
    CHECK(glTraceBeginFIXPIPE("out=x.json") == GL_FALSE);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION);
    const std::string out = temp_path("misuse.json");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + out).c_str()) == GL_TRUE);
    CHECK(glTraceBeginFIXPIPE(("out=" + out).c_str()) == GL_FALSE);  // already tracing
    CHECK(glGetError() == GL_INVALID_OPERATION);
    CHECK(glTraceEndFIXPIPE() == GL_TRUE);
    CHECK(std::filesystem::exists(out));
    std::filesystem::remove(out);
    // The extension is announced, as programs are told to check.
    CHECK(std::string(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS))).find("GL_FIXPIPE_trace") !=
          std::string::npos);
}

TEST_CASE("trace: vertices through every space, window coordinates as snapped, and the depth-tested pixel history") {
    OffscreenContext c(64, 64);
    const std::string out = temp_path("depth.json");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + out + ";pixel=32,32;pixel=1,62").c_str()) == GL_TRUE);
    two_triangles();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const Json t = read_json(out);
    std::filesystem::remove(out);

    CHECK(t["format"] == "fixpipe-trace");
    CHECK(t["version"] == 1);
    CHECK(t["framebuffer"]["width"] == 64);
    CHECK(t["capped"] == false);
    REQUIRE(t["draws"].size() == 2);
    const Json& p0 = t["draws"][0]["primitives"][0];
    CHECK(t["draws"][0]["mode"] == "GL_TRIANGLES");
    // The viewport transform in GL window coordinates: window = ndc * scale + offset.
    CHECK(t["draws"][0]["viewport"]["scale"] == Json({32.0, 32.0, 0.5}));
    CHECK(t["draws"][0]["viewport"]["offset"] == Json({32.0, 32.0, 0.5}));
    CHECK(t["draws"][0]["modelview"][0] == 1.0);  // identity, column-major
    CHECK(p0["id"] == 0);
    CHECK(t["draws"][1]["primitives"][0]["id"] == 1);
    CHECK(p0["kind"] == "triangle");
    CHECK(p0["provoking"] == 2);
    REQUIRE(p0["vertices"].size() == 3);
    const float xs[3] = {-0.9f, 0.9f, 0.0f}, ys[3] = {-0.9f, -0.9f, 0.9f};
    for (int k = 0; k < 3; ++k) {
        const Json& v = p0["vertices"][k];
        CHECK(v["object"][0].get<float>() == xs[k]);
        CHECK(v["clip"][1].get<float>() == ys[k]);  // identity matrices: clip = object
        CHECK(v["ndc"][0].get<float>() == xs[k]);
        CHECK(v["window"][0].get<float>() == window_x(xs[k]));
        CHECK(v["window"][1].get<float>() == 64.0f - window_row_y(ys[k]));
        CHECK(v["window"][2].get<float>() == 0.5f);
        // What the rasterizer snapped: 1/256 pixel, round half to even, y counted down.
        CHECK(v["window_fixed"][0].get<long long>() == snapped(window_x(xs[k])));
        CHECK(v["window_fixed"][1].get<long long>() == snapped(window_row_y(ys[k])));
        CHECK(v["color"][0].get<float>() == 1.0f);
    }
    CHECK(p0["culled"] == false);
    CHECK(p0["facing"] == "front");
    CHECK(p0["signed_area"].get<double>() > 0);
    CHECK(p0["clipping"].is_null());
    const Json& r0 = p0["raster"];
    REQUIRE(r0["bbox"].size() == 4);
    CHECK(r0["edges"].size() == 3);
    CHECK(r0["fragments"].get<long long>() > 1000);

    // Pixel (32, 32): cleared, then red passes the depth test, then green fails it.
    const Json& px = t["pixels"][0];
    CHECK(px["x"] == 32);
    CHECK(px["y"] == 32);
    const Json& h = px["history"];
    REQUIRE(h.size() == 3);
    CHECK(h[0]["event"] == "glClear");
    CHECK(h[1]["primitive"] == 0);
    CHECK(h[1]["draw"] == 0);
    CHECK(h[1]["tests"]["depth"]["func"] == "GL_LESS");
    CHECK(h[1]["tests"]["depth"]["pass"] == true);
    CHECK(h[1]["tests"]["depth"]["buffer"] == 0xFFFFFF);
    CHECK(h[1]["color_before"] == Json({0, 0, 0, 0}));
    CHECK(h[1]["color_after"] == Json({255, 0, 0, 255}));
    CHECK(h[1]["written"] == true);
    CHECK(h[2]["primitive"] == 1);
    CHECK(h[2]["tests"]["depth"]["pass"] == false);
    CHECK(h[2]["tests"]["depth"]["buffer"] == h[1]["tests"]["depth"]["fragment"]);
    CHECK(h[2]["written"] == false);
    CHECK(h[2]["color_after"] == Json({255, 0, 0, 255}));
    // The history's last colour is the framebuffer's.
    const std::uint8_t* fb = c.at(32, 32);
    CHECK(px["final"] == Json({fb[0], fb[1], fb[2], fb[3]}));
    CHECK(h.back()["color_after"] == px["final"]);
    // Pixel (1, 62) is outside both triangles: only the clear.
    REQUIRE(t["pixels"][1]["history"].size() == 1);
    // Frames: one after each primitive, as the stepper shows them.
    REQUIRE(t["frames"].size() == 2);
    CHECK(t["frames"][1]["primitive"] == 1);
    CHECK(t["frames"][0]["image"].get<std::string>().rfind("data:image/png;base64,", 0) == 0);
    for (const char* s : {"color", "depth", "primitive_id", "overdraw", "wireframe", "removed"})
        CHECK(t["stage_images"].contains(s));
}

TEST_CASE("trace: culling and clipping are recorded with their reasons and the clipper's new vertices") {
    OffscreenContext c(64, 64);
    const std::string out = temp_path("clip.json");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + out).c_str()) == GL_TRUE);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);  // clockwise: back-facing, culled
    glVertex2f(0.0f, 0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(-0.5f, -0.5f);  // counter-clockwise, one vertex beyond x = w
    glVertex2f(3.0f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const Json t = read_json(out);
    std::filesystem::remove(out);
    const Json& prims = t["draws"][0]["primitives"];
    REQUIRE(prims.size() == 2);
    CHECK(prims[0]["culled"] == true);
    CHECK(prims[0]["facing"] == "back");
    CHECK(prims[0]["cull_reason"].get<std::string>().find("GL_BACK") != std::string::npos);
    CHECK(prims[0]["raster"]["fragments"] == 0);
    const Json& clip = prims[1]["clipping"];
    REQUIRE(clip.is_object());
    CHECK(clip["planes"].get<std::string>().find("x <= w (right)") != std::string::npos);
    CHECK(clip["output_vertices"] == 4);
    REQUIRE(clip["new_vertices"].size() == 2);
    for (const Json& nv : clip["new_vertices"]) {
        CHECK(nv["t"].get<float>() > 0.0f);
        CHECK(nv["t"].get<float>() < 1.0f);
        CHECK(nv["clip"][0].get<float>() == doctest::Approx(1.0));  // on x = w
        CHECK(nv["window"][0].get<float>() == doctest::Approx(64.0));
        CHECK(nv["on_planes"] == "x <= w (right)");
    }
    CHECK(prims[1]["pieces"].size() == 2);  // the clipped quadrilateral, as a fan of two triangles
    CHECK(prims[1]["raster"]["fragments"].get<long long>() > 0);
}

TEST_CASE("trace: blending, lighting and texturing terms are the ones that produced the pixel") {
    OffscreenContext c(64, 64);
    const std::string out = temp_path("terms.json");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + out + ";pixel=32,32").c_str()) == GL_TRUE);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // Lit: directional light along +z, normal +z, material diffuse 0.8: n.L = 1.
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float light[4] = {0, 0, 1, 0}, diffuse[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glNormal3f(0, 0, 1);
    triangle(0.0f, 1, 1, 1);
    glDisable(GL_LIGHTING);
    // Blended over it: alpha 0.5 red, SRC_ALPHA / ONE_MINUS_SRC_ALPHA.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    triangle(0.0f, 1, 0, 0, 0.5f);
    glDisable(GL_BLEND);
    // Textured: a 2x2 texture with REPLACE, nearest.
    const GLubyte tex[16] = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.1f, 0.1f);
    glVertex2f(-0.9f, -0.9f);
    glTexCoord2f(0.9f, 0.1f);
    glVertex2f(0.9f, -0.9f);
    glTexCoord2f(0.5f, 0.9f);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const Json t = read_json(out);
    std::filesystem::remove(out);

    const Json& lit = t["draws"][0]["primitives"][0]["vertices"][0];
    REQUIRE(lit.contains("lighting"));
    const Json& l0 = lit["lighting"]["lights"][0];
    CHECK(l0["light"] == "GL_LIGHT0");
    CHECK(l0["n_dot_l"].get<float>() == 1.0f);
    CHECK(l0["diffuse"][0].get<float>() == 0.8f);
    CHECK(lit["lighting"]["scene_ambient"][0].get<float>() == doctest::Approx(0.04));  // 0.2 * 0.2
    CHECK(lit["eye_normal"] == Json({0.0, 0.0, 1.0}));
    CHECK(lit["color"][0].get<float>() == doctest::Approx(0.84));

    const Json& h = t["pixels"][0]["history"];
    REQUIRE(h.size() == 4);  // clear, lit, blended, textured
    const Json& blend = h[2]["fragment"]["blend"];
    const int alpha = h[2]["fragment"]["quantized"][3];
    CHECK(alpha == 128);
    CHECK(blend["fs"][0] == alpha);
    CHECK(blend["fd"][0] == 255 - alpha);
    CHECK(blend["dst"] == h[1]["color_after"]);
    CHECK(blend["result"] == h[2]["color_after"]);
    CHECK(blend["src_factor"] == "GL_SRC_ALPHA / GL_SRC_ALPHA");
    const Json& unit = h[3]["fragment"]["texture"][0];
    CHECK(unit["unit"] == 0);
    const Json& texel = unit["texel"];
    const Json& written = h[3]["color_after"];
    for (int ch = 0; ch < 3; ++ch) CHECK(std::lround(texel[ch].get<float>() * 255.0f) == written[ch].get<int>());
    // NEAREST: the one texel the lookup read is the filtered texel, and it is one of the image's.
    CHECK(unit["filter"] == "nearest");
    REQUIRE(unit["fetched"].size() == 1);
    REQUIRE(unit["fetched"][0]["texels"].size() == 1);
    const Json& fetched = unit["fetched"][0]["texels"][0];
    CHECK(fetched["rgba"] == texel);
    const int ti = fetched["i"], tj = fetched["j"];
    REQUIRE((ti >= 0 && ti < 2 && tj >= 0 && tj < 2));
    CHECK(std::lround(fetched["rgba"][0].get<float>() * 255.0f) == tex[(tj * 2 + ti) * 4]);
    const std::uint8_t* fb = c.at(32, 32);
    CHECK(written == Json({fb[0], fb[1], fb[2], fb[3]}));
    CHECK(t["pixels"][0]["final"] == written);
    CHECK(t["stage_images"].contains("mip_level"));
}

TEST_CASE("trace: step mode stops the picture after K primitives or K fragments") {
    std::vector<std::uint8_t> first_only;
    {
        OffscreenContext ref(64, 64);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        triangle(0.0f, 1, 0, 0);
        glFinish();
        first_only = ref.pixels;
    }
    std::vector<std::uint8_t> both;
    {
        OffscreenContext ref(64, 64);
        glEnable(GL_DEPTH_TEST);
        triangle(0.5f, 0, 1, 0);  // green alone, so the step image must differ from the full one
        glFinish();
        both = ref.pixels;
    }
    OffscreenContext c(64, 64);
    REQUIRE(glTraceBeginFIXPIPE("step=1") == GL_TRUE);
    two_triangles();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    glFinish();
    CHECK(c.pixels == first_only);
    CHECK(c.pixels != both);

    OffscreenContext f(64, 64);
    REQUIRE(glTraceBeginFIXPIPE("step_fragments=100") == GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    triangle(0.0f, 1, 1, 1);
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    int lit_pixels = 0;
    for (std::size_t i = 0; i < f.pixels.size(); i += 4) lit_pixels += f.pixels[i] == 255;
    CHECK(lit_pixels == 100);
}

TEST_CASE("trace: the recording limit caps primitives and says so") {
    OffscreenContext c(32, 32);
    const std::string out = temp_path("capped.json");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + out + ";limit=2").c_str()) == GL_TRUE);
    for (int k = 0; k < 5; ++k) triangle(0.0f, 1, 1, 1);
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const Json t = read_json(out);
    std::filesystem::remove(out);
    CHECK(t["capped"] == true);
    CHECK(t["cap_note"].get<std::string>().find("5 primitives were drawn, 2 recorded") != std::string::npos);
    CHECK(t["draws"].size() == 2);
    CHECK(t["primitives_drawn"] == 5);
}

TEST_CASE("trace: draws=A-B records only those draws, and the text and HTML forms carry the same trace") {
    OffscreenContext c(64, 64);
    const std::string txt = temp_path("t.txt"), html = temp_path("t.html");
    REQUIRE(glTraceBeginFIXPIPE(("out=" + txt + ";pixel=32,32;draws=1").c_str()) == GL_TRUE);
    two_triangles();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const std::string text = read_file(txt);
    CHECK(text.find("== draw 1: glBegin/glEnd GL_TRIANGLES") != std::string::npos);
    CHECK(text.find("== draw 0") == std::string::npos);
    CHECK(text.find("depth test   fragment") != std::string::npos);
    CHECK(text.find("-> fail") != std::string::npos);

    REQUIRE(glTraceBeginFIXPIPE(("out=" + html + ";pixel=32,32").c_str()) == GL_TRUE);
    two_triangles();
    REQUIRE(glTraceEndFIXPIPE() == GL_TRUE);
    const std::string page = read_file(html);
    const std::string open = "<script id=\"trace-data\" type=\"application/json\">";
    const std::size_t a = page.find(open);
    REQUIRE(a != std::string::npos);
    const std::size_t b = page.find("</script>", a);
    REQUIRE(b != std::string::npos);
    CHECK(page.find("__FIXPIPE_TRACE_JSON__") == std::string::npos);
    CHECK(page.find("http://") == std::string::npos);  // self-contained: no network
    const Json t = Json::parse(page.substr(a + open.size(), b - a - open.size()));
    CHECK(t["draws"].size() == 2);
    CHECK(t["pixels"][0]["history"].size() == 3);
    std::filesystem::remove(txt);
    std::filesystem::remove(html);
}
