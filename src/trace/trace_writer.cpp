// Writing a trace: JSON (the documented schema, docs/tracing.md), the same JSON inside the
// self-contained HTML stepper, or text that reads like a worked textbook example.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "trace/stepper_html.hpp"
#include "trace/trace_recorder.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace fixpipe::trace {

using Json = nlohmann::ordered_json;

// ---- images ----

std::string encode_png(const Image& image) {
    std::string out;
    if (image.width <= 0 || image.height <= 0) return out;
    stbi_write_png_compression_level = 1;  // frames are many: favour speed over size
    auto append = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4);
    return out;
}

std::string to_data_uri(const std::string& png) {
    static const char* const kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s = "data:image/png;base64,";
    s.reserve(s.size() + (png.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < png.size(); i += 3) {
        const std::uint32_t b0 = static_cast<std::uint8_t>(png[i]);
        const std::uint32_t b1 = i + 1 < png.size() ? static_cast<std::uint8_t>(png[i + 1]) : 0u;
        const std::uint32_t b2 = i + 2 < png.size() ? static_cast<std::uint8_t>(png[i + 2]) : 0u;
        const std::uint32_t v = b0 << 16 | b1 << 8 | b2;
        s += kB64[v >> 18 & 63];
        s += kB64[v >> 12 & 63];
        s += i + 1 < png.size() ? kB64[v >> 6 & 63] : '=';
        s += i + 2 < png.size() ? kB64[v & 63] : '=';
    }
    return s;
}

namespace {

// A float as the shortest decimal that reads back as the same float (so 0.3f prints 0.3).
double shortest(float v) {
    if (!std::isfinite(v)) return static_cast<double>(v);
    char buf[32];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    *p = 0;
    return std::strtod(buf, nullptr);
}

Json floats(const float* v, int n) {
    Json a = Json::array();
    for (int i = 0; i < n; ++i) a.push_back(shortest(v[i]));
    return a;
}
Json bytes(const std::uint8_t* v, int n = 4) {
    Json a = Json::array();
    for (int i = 0; i < n; ++i) a.push_back(v[i]);
    return a;
}

const char* compare_name(CompareFunc f) {
    static const char* const k[] = {"GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL",
                                    "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"};
    return k[static_cast<int>(f)];
}
const char* factor_name(BlendFactor f) {
    static const char* const k[] = {"GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                                    "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                                    "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR",
                                    "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA"};
    return k[static_cast<int>(f)];
}
const char* equation_name(BlendEquation e) {
    static const char* const k[] = {"GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"};
    return k[static_cast<int>(e)];
}
const char* kind_name(PrimitiveKind k) {
    return k == PrimitiveKind::Triangle ? "triangle" : k == PrimitiveKind::Line ? "line" : "point";
}

Json lighting_json(const LightingExplanation& l) {
    Json j;
    j["formula"] = "color = emission + ambient_material*ambient_model + sum_i att_i*spot_i*(ambient_i + "
                   "max(n.L_i,0)*diffuse_i + (n.h_i)^shininess*specular_i)";
    j["normal"] = floats(l.normal, 3);
    j["emission"] = floats(l.emission, 3);
    j["scene_ambient"] = floats(l.scene_ambient, 3);
    j["shininess"] = shortest(l.shininess);
    Json lights = Json::array();
    for (int i = 0; i < l.light_count; ++i) {
        const LightContribution& c = l.light[i];
        Json one;
        one["light"] = "GL_LIGHT" + std::to_string(c.number);
        one["n_dot_l"] = shortest(c.n_dot_l);
        one["n_dot_h"] = shortest(c.n_dot_h);
        one["attenuation"] = shortest(c.attenuation);
        one["spot"] = shortest(c.spot);
        one["ambient"] = floats(c.ambient, 3);
        one["diffuse"] = floats(c.diffuse, 3);
        one["specular"] = floats(c.specular, 3);
        lights.push_back(one);
    }
    j["lights"] = lights;
    return j;
}

Json vertex_json(const VertexRecord& v) {
    Json j;
    j["index"] = v.index;
    j["object"] = floats(v.object, 4);
    j["eye"] = floats(v.eye, 4);
    if (v.lit) j["eye_normal"] = floats(v.lighting.normal, 3);
    j["clip"] = floats(v.clip, 4);
    if (v.projected) {
        j["ndc"] = floats(v.ndc, 3);
        j["window"] = floats(v.window, 3);
        j["window_fixed"] = {v.window_fixed[0], v.window_fixed[1]};
    } else {
        j["ndc"] = nullptr;
        j["window"] = nullptr;
        j["window_fixed"] = nullptr;
        j["note"] = "outside the view volume: projected only after clipping";
    }
    j["color"] = floats(v.color, 4);
    j["texcoord"] = floats(v.texcoord, 4);
    if (v.lit) j["lighting"] = lighting_json(v.lighting);
    return j;
}

Json primitive_json(const PrimitiveRecord& p) {
    Json j;
    j["id"] = p.id;
    j["kind"] = kind_name(p.kind);
    Json vs = Json::array();
    for (const VertexRecord& v : p.vertices) vs.push_back(vertex_json(v));
    j["vertices"] = vs;
    j["provoking"] = p.provoking;
    const RasterRecord* first = p.raster.empty() ? nullptr : &p.raster.front();
    if (p.kind == PrimitiveKind::Triangle && first && first->has_setup) {
        j["signed_area"] = shortest(first->signed_area);
        j["facing"] = first->front ? "front" : "back";
    }
    bool culled = false;
    for (const RasterRecord& r : p.raster) culled = culled || r.fate.rfind("culled", 0) == 0;
    j["culled"] = culled;
    j["cull_reason"] = culled ? first->fate : "";
    if (!p.rejected.empty()) j["rejected"] = p.rejected;
    if (p.clipped) {
        Json c;
        c["planes"] = p.clip_planes;
        c["output_vertices"] = p.clip_output_vertices;
        Json nv = Json::array();
        for (const NewVertexRecord& n : p.new_vertices) {
            Json v;
            v["t"] = shortest(n.t);
            v["from"] = n.from;
            v["to"] = n.to;
            v["on_planes"] = n.planes;
            v["clip"] = floats(n.clip, 4);
            v["window"] = floats(n.window, 3);
            nv.push_back(v);
        }
        c["new_vertices"] = nv;
        j["clipping"] = c;
    } else {
        j["clipping"] = nullptr;
    }
    // "raster": the first (or only) rasterized piece; "pieces": every triangle after clipping.
    Json pieces = Json::array();
    for (const RasterRecord& r : p.raster) {
        Json rr;
        rr["fate"] = r.fate;
        if (r.has_bbox) rr["bbox"] = {r.bbox[0], r.bbox[1], r.bbox[2], r.bbox[3]};
        else rr["bbox"] = nullptr;
        if (r.has_setup) {
            rr["signed_area"] = shortest(r.signed_area);
            Json edges = Json::array();
            for (const auto& e : r.edges) edges.push_back({{"c", e[0]}, {"dcdx", e[1]}, {"dcdy", e[2]}});
            rr["edges"] = edges;
            Json w = Json::array();
            for (int k = 0; k < r.vertex_count; ++k) w.push_back(floats(r.window[k], 2));
            rr["window"] = w;
        }
        rr["fragments"] = r.fragments;
        pieces.push_back(rr);
    }
    Json raster;
    if (!p.raster.empty()) {
        raster = pieces[0];
        // One bounding box over all pieces.
        bool any = false;
        int bb[4] = {0, 0, 0, 0};
        for (const RasterRecord& r : p.raster) {
            if (!r.has_bbox) continue;
            if (!any) std::copy_n(r.bbox, 4, bb);
            bb[0] = std::min(bb[0], r.bbox[0]);
            bb[1] = std::min(bb[1], r.bbox[1]);
            bb[2] = std::max(bb[2], r.bbox[2]);
            bb[3] = std::max(bb[3], r.bbox[3]);
            any = true;
        }
        raster["bbox"] = any ? Json{bb[0], bb[1], bb[2], bb[3]} : Json(nullptr);
        raster["fragments"] = p.fragments;
    }
    j["raster"] = p.raster.empty() ? Json(nullptr) : raster;
    j["pieces"] = pieces;
    return j;
}

Json history_json(const HistoryEntry& e) {
    const FragmentProbe& f = e.probe;
    Json j;
    j["draw"] = e.draw;
    j["primitive"] = e.primitive;
    if (!e.event.empty()) {
        j["event"] = e.event;
        j["color_before"] = bytes(f.color_before);
        j["color_after"] = bytes(f.color_after);
        j["written"] = true;
        return j;
    }
    j["depth"] = shortest(f.z);
    Json tests;
    tests["scissor"] = true;  // fragments outside the scissor box are never produced
    if (f.stippled_out) tests["polygon_stipple"] = false;
    if (f.alpha_tested)
        tests["alpha"] = {{"func", compare_name(e.alpha_func)}, {"ref", e.alpha_ref}, {"value", f.quantized[3]},
                          {"pass", f.alpha_pass}};
    if (f.stencil_tested)
        tests["stencil"] = {{"func", compare_name(e.stencil_func)}, {"ref", e.stencil_ref},
                            {"buffer", f.stencil_before}, {"after", f.stencil_after}, {"pass", f.stencil_pass}};
    if (f.depth_tested)
        tests["depth"] = {{"func", compare_name(e.depth_func)}, {"fragment", f.depth_fragment},
                          {"buffer", f.depth_before}, {"after", f.depth_after}, {"pass", f.depth_pass}};
    j["tests"] = tests;
    j["color_before"] = bytes(f.color_before);
    j["color_after"] = bytes(f.color_after);
    j["written"] = f.written;
    Json frag;
    frag["facing"] = e.front_facing ? "front" : "back";
    frag["color"] = floats(f.primary, 4);
    if (f.color_sum) frag["secondary_color"] = floats(f.secondary, 4);
    if (f.textured) {
        Json units = Json::array();
        for (int k = 0; k < f.texturing.count; ++k) {
            const TextureUnitProbe& u = f.texturing.unit[k];
            Json t;
            t["unit"] = u.unit;
            t["texcoord"] = floats(u.coord, 4);
            t["st"] = {shortest(u.s), shortest(u.t)};
            if (u.has_lod) {
                t["rho2"] = shortest(u.rho2);
                t["minify"] = u.lod.minify;
                t["levels"] = {u.lod.level0, u.lod.level1};
                t["level_weight"] = shortest(u.lod.weight);
            }
            t["texel"] = floats(u.texel, 4);
            t["filter"] = u.lookup.linear ? "linear" : "nearest";
            if (u.lookup.levels == 2) t["level_blend"] = shortest(u.lookup.level_weight);
            Json looks = Json::array();
            for (int l = 0; l < u.lookup.levels; ++l) {
                const LevelLookup& d = u.lookup.level[l];
                Json lj;
                lj["level"] = d.level;
                if (u.lookup.linear) lj["weights"] = {shortest(d.weight_s), shortest(d.weight_t)};
                Json texels = Json::array();
                for (int n = 0; n < d.count; ++n)
                    texels.push_back({{"i", d.texel[n].i}, {"j", d.texel[n].j}, {"rgba", floats(d.texel[n].rgba, 4)}});
                lj["texels"] = texels;
                looks.push_back(lj);
            }
            t["fetched"] = looks;
            t["texenv"] = floats(u.env_result, 4);
            units.push_back(t);
        }
        frag["texture"] = units;
        frag["after_texturing"] = floats(f.after_texturing, 4);
    }
    if (f.color_sum) frag["after_color_sum"] = floats(f.after_color_sum, 4);
    if (f.fogged) frag["fog"] = {{"coordinate", shortest(f.fog_coord)}, {"color", floats(f.after_fog, 4)}};
    frag["quantized"] = bytes(f.quantized);
    if (f.blended) {
        const BlendConfig& b = e.blend;
        frag["blend"] = {{"equation", std::string(equation_name(b.eq_rgb)) + " / " + equation_name(b.eq_alpha)},
                         {"src_factor", std::string(factor_name(b.src_rgb)) + " / " + factor_name(b.src_alpha)},
                         {"dst_factor", std::string(factor_name(b.dst_rgb)) + " / " + factor_name(b.dst_alpha)},
                         {"src", bytes(f.quantized)},
                         {"dst", bytes(f.color_before)},
                         {"fs", bytes(f.src_factor)},
                         {"fd", bytes(f.dst_factor)},
                         {"result", bytes(f.blended_color)}};
    }
    if (f.logic_op) frag["logic_op_result"] = bytes(f.blended_color);
    j["fragment"] = frag;
    return j;
}

// ---- stage images ----

void heat(float t, std::uint8_t* out) {  // 0 black -> blue -> green -> yellow -> red
    static const float k[5][3] = {{0, 0, 0}, {0, 0, 255}, {0, 200, 0}, {255, 230, 0}, {230, 0, 0}};
    t = std::clamp(t, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(3, static_cast<int>(t));
    const float f = t - static_cast<float>(i);
    for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(k[i][c] + f * (k[i + 1][c] - k[i][c]));
    out[3] = 255;
}

Image blank(const TraceRecorder& r) {
    Image im;
    im.width = r.width();
    im.height = r.height();
    im.rgba.assign(static_cast<std::size_t>(im.width) * im.height * 4, 0);
    for (std::size_t i = 3; i < im.rgba.size(); i += 4) im.rgba[i] = 255;
    return im;
}

Image dimmed(const TraceRecorder& r, float f) {
    Image im = r.final_color();
    if (im.rgba.empty()) return blank(r);
    for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) im.rgba[i + c] = static_cast<std::uint8_t>(im.rgba[i + c] * f);
        im.rgba[i + 3] = 255;
    }
    return im;
}

void plot(Image& im, int x, int row, const std::uint8_t rgb[3], float alpha = 1.0f) {
    if (x < 0 || row < 0 || x >= im.width || row >= im.height) return;
    std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(row) * im.width + x) * 4];
    for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(p[c] + alpha * (rgb[c] - p[c]));
}

// A line between GL window positions (y up), one pixel wide.
void draw_segment(Image& im, const float* a, const float* b, const std::uint8_t rgb[3]) {
    const float ax = a[0] - 0.5f, ay = static_cast<float>(im.height) - a[1] - 0.5f;
    const float bx = b[0] - 0.5f, by = static_cast<float>(im.height) - b[1] - 0.5f;
    const float len = std::max(std::fabs(bx - ax), std::fabs(by - ay));
    if (!std::isfinite(len) || len > 1e5f) return;
    const int n = static_cast<int>(std::ceil(len)) + 1;
    for (int i = 0; i <= n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        plot(im, static_cast<int>(std::lround(ax + t * (bx - ax))), static_cast<int>(std::lround(ay + t * (by - ay))), rgb);
    }
}

void fill_triangle(Image& im, const float (*w)[2], const std::uint8_t rgb[3], float alpha) {
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, w[k][0]);
        x1 = std::max(x1, w[k][0]);
        y0 = std::min(y0, w[k][1]);
        y1 = std::max(y1, w[k][1]);
    }
    const int ix0 = std::max(0, static_cast<int>(std::floor(x0))), ix1 = std::min(im.width - 1, static_cast<int>(x1));
    const int iy0 = std::max(0, static_cast<int>(std::floor(y0))), iy1 = std::min(im.height - 1, static_cast<int>(y1));
    auto edge = [](const float* a, const float* b, float px, float py) {
        return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
    };
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
            const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
            const float e0 = edge(w[0], w[1], px, py), e1 = edge(w[1], w[2], px, py), e2 = edge(w[2], w[0], px, py);
            if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))
                plot(im, x, im.height - 1 - y, rgb, alpha);
        }
}

struct StageImage {
    const char* name;
    std::string caption;
    Image image;
};

std::vector<StageImage> stage_images(const TraceRecorder& r) {
    std::vector<StageImage> out;
    const int w = r.width(), h = r.height();
    if (w <= 0 || h <= 0) return out;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    out.push_back({"color", "the colour buffer at the end of the trace", r.final_color()});
    if (!r.final_depth().empty()) {
        Image im = blank(r);
        for (std::size_t i = 0; i < n; ++i) {
            const auto v = static_cast<std::uint8_t>(std::lround(std::clamp(r.final_depth()[i], 0.0f, 1.0f) * 255.0f));
            im.rgba[i * 4] = im.rgba[i * 4 + 1] = im.rgba[i * 4 + 2] = v;
        }
        out.push_back({"depth", "the depth buffer: black = near (0), white = far (1)", im});
    }
    {
        Image im = blank(r);
        for (std::size_t i = 0; i < n; ++i) {
            const std::int64_t id = r.primitive_id()[i];
            if (id < 0) continue;
            const auto hsh = static_cast<std::uint32_t>(id) * 2654435761u;
            im.rgba[i * 4] = static_cast<std::uint8_t>(64 + (hsh >> 8 & 191));
            im.rgba[i * 4 + 1] = static_cast<std::uint8_t>(64 + (hsh >> 16 & 191));
            im.rgba[i * 4 + 2] = static_cast<std::uint8_t>(64 + (hsh >> 24 & 191));
        }
        out.push_back({"primitive_id", "which primitive wrote each pixel last (false colour; black: none)", im});
    }
    {
        std::uint32_t mx = 0;
        for (std::uint32_t v : r.overdraw()) mx = std::max(mx, v);
        Image im = blank(r);
        for (std::size_t i = 0; i < n; ++i)
            if (r.overdraw()[i]) heat(static_cast<float>(r.overdraw()[i]) / static_cast<float>(std::max(1u, mx)), &im.rgba[i * 4]);
        out.push_back({"overdraw", "fragments per pixel, blue = 1 ... red = " + std::to_string(mx), im});
    }
    {
        Image im = dimmed(r, 0.45f);
        const std::uint8_t green[3] = {80, 255, 80};
        for (const DrawRecord& d : r.draws())
            for (const PrimitiveRecord& p : d.primitives)
                for (const RasterRecord& rr : p.raster)
                    if (rr.has_setup && rr.fate == "rasterized")
                        for (int k = 0; k < 3; ++k) draw_segment(im, rr.window[k], rr.window[(k + 1) % 3], green);
        out.push_back({"wireframe", "the triangles after clipping, as rasterized, over the image", im});
    }
    {
        Image im = dimmed(r, 0.35f);
        const std::uint8_t red[3] = {255, 40, 40}, orange[3] = {255, 160, 0};
        for (const DrawRecord& d : r.draws())
            for (const PrimitiveRecord& p : d.primitives)
                for (const RasterRecord& rr : p.raster) {
                    if (!rr.has_setup) continue;
                    if (rr.fate.rfind("culled", 0) == 0) {
                        fill_triangle(im, rr.window, red, 0.35f);
                        for (int k = 0; k < 3; ++k) draw_segment(im, rr.window[k], rr.window[(k + 1) % 3], red);
                    } else if (p.clipped) {
                        for (int k = 0; k < 3; ++k) draw_segment(im, rr.window[k], rr.window[(k + 1) % 3], orange);
                    }
                }
        out.push_back({"removed", "red: triangles removed by culling; orange: the pieces left of clipped primitives", im});
    }
    if (r.textured()) {
        Image im = blank(r);
        float mx = 0;
        for (float v : r.mip_level()) mx = std::max(mx, v);
        for (std::size_t i = 0; i < n; ++i)
            if (r.mip_level()[i] >= 0) heat(0.25f + 0.75f * r.mip_level()[i] / std::max(1.0f, mx), &im.rgba[i * 4]);
        char cap[96];
        std::snprintf(cap, sizeof cap, "mipmap level sampled by unit 0: blue = level 0 ... red = level %.2g", mx);
        out.push_back({"mip_level", cap, im});
    }
    return out;
}

Json trace_json(const TraceRecorder& r) {
    const TraceConfig& cfg = r.config();
    Json j;
    j["format"] = "fixpipe-trace";
    j["version"] = 1;
    j["framebuffer"] = {{"width", r.width()}, {"height", r.height()}};
    j["capped"] = r.capped();
    j["cap_note"] = r.capped() ? "limit=" + std::to_string(cfg.limit) + ": " + std::to_string(r.primitive_count()) +
                                     " primitives were drawn, " + std::to_string(r.recorded_primitives()) +
                                     " recorded; pixel histories keep at most " + std::to_string(cfg.limit) +
                                     " entries"
                               : "";
    j["limit"] = cfg.limit;
    j["step"] = cfg.step >= 0 ? Json(cfg.step) : Json(nullptr);
    j["step_fragments"] = cfg.step_fragments >= 0 ? Json(cfg.step_fragments) : Json(nullptr);
    j["primitives_drawn"] = r.primitive_count();
    Json tp = Json::array();
    for (const TracedPixel& p : cfg.pixels) tp.push_back({p.x, p.y});
    j["traced_pixels"] = tp;
    Json draws = Json::array();
    for (const DrawRecord& d : r.draws()) {
        Json dj;
        dj["id"] = d.id;
        dj["call"] = d.call;
        dj["mode"] = d.mode;
        dj["vertex_count"] = d.vertex_count;
        dj["modelview"] = floats(d.modelview.m.data(), 16);  // column-major, as glGetFloatv
        dj["modelview_projection"] = floats(d.modelview_projection.m.data(), 16);
        dj["viewport"] = {{"scale", floats(d.viewport_scale, 3)}, {"offset", floats(d.viewport_offset, 3)}};
        Json ps = Json::array();
        for (const PrimitiveRecord& p : d.primitives) ps.push_back(primitive_json(p));
        dj["primitives"] = ps;
        draws.push_back(dj);
    }
    j["draws"] = draws;
    Json pixels = Json::array();
    for (const PixelRecord& p : r.pixels()) {
        Json pj;
        pj["x"] = p.x;
        pj["y"] = p.y;
        const Image& fc = r.final_color();
        if (p.x < fc.width && p.y < fc.height && !fc.rgba.empty())
            pj["final"] = bytes(&fc.rgba[(static_cast<std::size_t>(fc.height - 1 - p.y) * fc.width + p.x) * 4]);
        else
            pj["final"] = nullptr;
        pj["capped"] = p.capped;
        Json hist = Json::array();
        for (const HistoryEntry& e : p.history) hist.push_back(history_json(e));
        pj["history"] = hist;
        pixels.push_back(pj);
    }
    j["pixels"] = pixels;
    Json frames = Json::array();
    for (const TraceRecorder::Frame& f : r.frames()) frames.push_back({{"primitive", f.primitive}, {"image", to_data_uri(f.png)}});
    j["frames"] = frames;
    Json images, captions;
    for (const StageImage& s : stage_images(r)) {
        images[s.name] = to_data_uri(encode_png(s.image));
        captions[s.name] = s.caption;
    }
    j["stage_images"] = images;
    j["stage_captions"] = captions;
    return j;
}

// ---- text ----

std::string fmt(const float* v, int n) {
    std::string s = "(";
    for (int i = 0; i < n; ++i) {
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", static_cast<double>(v[i]));
        s += (i ? ", " : "") + std::string(b);
    }
    return s + ")";
}
std::string fmt8(const std::uint8_t* v) {
    return "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + ", " +
           std::to_string(v[3]) + ")";
}

std::string matrix_rows(const Matrix& m, const char* indent) {
    std::string s;
    for (int r = 0; r < 4; ++r) {
        float row[4];
        for (int c = 0; c < 4; ++c) row[c] = m.at(r, c);
        s += indent + fmt(row, 4) + "\n";
    }
    return s;
}

void text_vertex(std::ostream& o, const VertexRecord& v, int k, const DrawRecord& d) {
    o << "    vertex " << k << " (vertex " << v.index << " of the draw)\n";
    o << "      object       v      = " << fmt(v.object, 4) << "\n";
    o << "      eye          e = M v = " << fmt(v.eye, 4) << "        (M: the modelview matrix)\n";
    o << "      clip         c = P M v = " << fmt(v.clip, 4) << "\n";
    if (v.projected) {
        o << "      NDC          c.xyz / c.w = " << fmt(v.ndc, 3) << "\n";
        o << "      window       x = x_ndc * w/2 + (x0 + w/2), y = y_ndc * h/2 + (y0 + h/2), z = z_ndc * (f-n)/2 + (n+f)/2\n";
        for (int c = 0; c < 3; ++c)
            o << "                   " << "xyz"[c] << " = " << v.ndc[c] << " * " << d.viewport_scale[c] << " + "
              << d.viewport_offset[c] << " = " << v.window[c] << "\n";
        o << "      fixed point  round((x - 0.5) * 256), row-down y: (" << v.window_fixed[0] << ", " << v.window_fixed[1]
          << ") = (" << static_cast<double>(v.window_fixed[0]) / 256.0 << ", "
          << static_cast<double>(v.window_fixed[1]) / 256.0 << ") + 0.5 pixels\n";
    } else {
        o << "      outside the view volume (some |x|, |y|, |z| > w): window coordinates come from clipping\n";
    }
    if (v.lit) {
        const LightingExplanation& l = v.lighting;
        o << "      lighting     color = emission + a_mat * a_model + sum_i att_i spot_i (a_i + max(n.L_i, 0) d_i + "
             "(n.h_i)^s s_i)\n";
        o << "                   n = " << fmt(l.normal, 3) << ", s = " << l.shininess << "\n";
        o << "                   emission " << fmt(l.emission, 3) << " + scene ambient " << fmt(l.scene_ambient, 3) << "\n";
        for (int i = 0; i < l.light_count; ++i) {
            const LightContribution& c = l.light[i];
            o << "                   GL_LIGHT" << c.number << ": n.L = " << c.n_dot_l << ", n.h = " << c.n_dot_h
              << ", att = " << c.attenuation << ", spot = " << c.spot << " -> ambient " << fmt(c.ambient, 3)
              << " + diffuse " << fmt(c.diffuse, 3) << " + specular " << fmt(c.specular, 3) << "\n";
        }
    }
    o << "      color        " << fmt(v.color, 4) << "\n";
}

std::string trace_text(const TraceRecorder& r) {
    std::ostringstream o;
    const TraceConfig& cfg = r.config();
    o << "fixpipe pipeline trace: framebuffer " << r.width() << " x " << r.height() << ", " << r.primitive_count()
      << " primitives drawn, " << r.recorded_primitives() << " recorded\n";
    if (r.capped())
        o << "CAPPED: limit=" << cfg.limit << " reached; later primitives and fragments were drawn but not recorded\n";
    if (cfg.step >= 0) o << "STEP MODE: only the first " << cfg.step << " primitives were drawn\n";
    if (cfg.step_fragments >= 0) o << "STEP MODE: only the first " << cfg.step_fragments << " fragments were processed\n";
    for (const DrawRecord& d : r.draws()) {
        o << "\n== draw " << d.id << ": " << d.call << " " << d.mode << ", " << d.vertex_count << " vertices ==\n";
        o << "  modelview M (rows):\n" << matrix_rows(d.modelview, "    ");
        o << "  projection times modelview P M (rows): clip = P M v\n" << matrix_rows(d.modelview_projection, "    ");
        for (const PrimitiveRecord& p : d.primitives) {
            o << "\n  primitive " << p.id << ": " << kind_name(p.kind) << ", provoking vertex " << p.provoking << "\n";
            for (std::size_t k = 0; k < p.vertices.size(); ++k) text_vertex(o, p.vertices[k], static_cast<int>(k), d);
            if (!p.rejected.empty()) o << "    rejected before clipping: " << p.rejected << "\n";
            if (p.clipped) {
                o << "    clipping     against " << p.clip_planes << ": " << p.clip_output_vertices << " vertices out\n";
                for (const NewVertexRecord& n : p.new_vertices)
                    o << "                 new vertex v = v" << n.from << " + t (v" << n.to << " - v" << n.from << "), t = " << n.t
                      << ", on " << n.planes << ", window " << fmt(n.window, 3) << "\n";
            }
            for (const RasterRecord& rr : p.raster) {
                if (rr.has_setup) {
                    o << "    set-up       2A = (x0-x1)(y2-y0) - (x2-x0)(y0-y1) in 1/256 pixels: area " << rr.signed_area
                      << " pixels^2 -> " << (rr.front ? "front" : "back") << "-facing\n";
                    for (int k = 0; k < 3; ++k)
                        o << "                 edge " << k << ": E(x, y) = c + 256 (dcdy y - dcdx x) > 0 inside, c = "
                          << rr.edges[k][0] << ", dcdx = " << rr.edges[k][1] << ", dcdy = " << rr.edges[k][2] << "\n";
                }
                o << "    raster       " << rr.fate;
                if (rr.has_bbox)
                    o << ", pixels [" << rr.bbox[0] << ".." << rr.bbox[2] << "] x [" << rr.bbox[1] << ".." << rr.bbox[3] << "]";
                o << ", " << rr.fragments << " fragments\n";
            }
        }
    }
    for (const PixelRecord& p : r.pixels()) {
        o << "\n== pixel (" << p.x << ", " << p.y << ") ==\n";
        for (std::size_t k = 0; k < p.history.size(); ++k) {
            const HistoryEntry& e = p.history[k];
            const FragmentProbe& f = e.probe;
            if (!e.event.empty()) {
                o << "  " << k + 1 << ". " << e.event << ": " << fmt8(f.color_before) << " -> " << fmt8(f.color_after) << "\n";
                continue;
            }
            o << "  " << k + 1 << ". fragment of primitive " << e.primitive << " (draw " << e.draw << "), z = " << f.z << "\n";
            o << "     colour       interpolated " << fmt(f.primary, 4) << "\n";
            for (int u = 0; u < f.texturing.count; ++u) {
                const TextureUnitProbe& t = f.texturing.unit[u];
                o << "     texture " << t.unit << "    (s/q, t/q) = (" << t.s << ", " << t.t << ")";
                if (t.has_lod) o << ", rho^2 = " << t.rho2 << ", levels " << t.lod.level0 << "/" << t.lod.level1;
                o << ", texel " << fmt(t.texel, 4) << " -> texenv " << fmt(t.env_result, 4) << "\n";
                for (int l = 0; l < t.lookup.levels; ++l) {
                    const LevelLookup& d = t.lookup.level[l];
                    o << "                  level " << d.level << " (" << (t.lookup.linear ? "linear" : "nearest");
                    if (t.lookup.linear) o << ", weights " << d.weight_s << " toward the second column, " << d.weight_t << " toward the second row";
                    o << "):";
                    for (int n = 0; n < d.count; ++n)
                        o << " [" << d.texel[n].i << "," << d.texel[n].j << "] " << fmt(d.texel[n].rgba, 4);
                    o << "\n";
                }
                if (t.lookup.levels == 2) o << "                  levels blended with weight " << t.lookup.level_weight << "\n";
            }
            if (f.color_sum) o << "     colour sum   + secondary = " << fmt(f.after_color_sum, 4) << "\n";
            if (f.fogged) o << "     fog          c = f C + (1 - f) C_fog, coordinate " << f.fog_coord << " -> " << fmt(f.after_fog, 4) << "\n";
            o << "     quantized    round(255 c) = " << fmt8(f.quantized) << "\n";
            if (f.alpha_tested)
                o << "     alpha test   " << static_cast<int>(f.quantized[3]) << " " << compare_name(e.alpha_func) << " "
                  << static_cast<int>(e.alpha_ref) << " -> " << (f.alpha_pass ? "pass" : "fail") << "\n";
            if (f.stencil_tested)
                o << "     stencil      ref " << static_cast<int>(e.stencil_ref) << " " << compare_name(e.stencil_func)
                  << " buffer " << static_cast<int>(f.stencil_before) << " -> " << (f.stencil_pass ? "pass" : "fail")
                  << ", stencil now " << static_cast<int>(f.stencil_after) << "\n";
            if (f.depth_tested)
                o << "     depth test   fragment " << f.depth_fragment << " " << compare_name(e.depth_func) << " buffer "
                  << f.depth_before << " -> " << (f.depth_pass ? "pass" : "fail") << "\n";
            if (f.blended)
                o << "     blend        src " << fmt8(f.quantized) << " * fs " << fmt8(f.src_factor) << " + dst "
                  << fmt8(f.color_before) << " * fd " << fmt8(f.dst_factor) << " (" << factor_name(e.blend.src_rgb) << ", "
                  << factor_name(e.blend.dst_rgb) << ") = " << fmt8(f.blended_color) << "\n";
            o << "     result       " << (f.written ? "written" : "discarded") << ": " << fmt8(f.color_before) << " -> "
              << fmt8(f.color_after) << "\n";
        }
        if (p.capped) o << "  (history capped at " << cfg.limit << " entries)\n";
        const Image& fc = r.final_color();
        if (p.x < fc.width && p.y < fc.height && !fc.rgba.empty())
            o << "  final colour " << fmt8(&fc.rgba[(static_cast<std::size_t>(fc.height - 1 - p.y) * fc.width + p.x) * 4]) << "\n";
        else
            o << "  outside the framebuffer\n";
    }
    return o.str();
}

}  // namespace

bool write_trace_file(const TraceRecorder& r, std::string& error) {
    const TraceConfig& cfg = r.config();
    if (cfg.out.empty()) return true;  // step mode without an output file
    std::string content;
    if (cfg.format == OutputFormat::Text) {
        content = trace_text(r);
    } else {
        std::string json = trace_json(r).dump(cfg.format == OutputFormat::Json ? 1 : -1);
        if (cfg.format == OutputFormat::Json) {
            content = std::move(json);
            content += '\n';
        } else {
            // Inside <script>, "</" would end the element: JSON allows "<\/" for the same text.
            std::string safe;
            safe.reserve(json.size());
            for (std::size_t i = 0; i < json.size(); ++i) {
                if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') safe += "<\\";
                else safe += json[i];
            }
            const std::string_view tpl = kStepperTemplate;
            const std::string_view mark = "__FIXPIPE_TRACE_JSON__";
            const std::size_t at = tpl.find(mark);
            if (at == std::string_view::npos) {
                error = "the HTML template has no data placeholder";
                return false;
            }
            content.reserve(tpl.size() + safe.size());
            content.append(tpl.substr(0, at));
            content.append(safe);
            content.append(tpl.substr(at + mark.size()));
        }
    }
    // Written to a temporary name first, so that a failed write leaves no partial file.
    const std::string tmp = cfg.out + ".part";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) {
            error = "cannot open '" + cfg.out + "' for writing";
            return false;
        }
        f.write(content.data(), static_cast<std::streamsize>(content.size()));
        f.close();
        if (!f) {
            std::remove(tmp.c_str());
            error = "writing '" + cfg.out + "' failed";
            return false;
        }
    }
    if (std::rename(tmp.c_str(), cfg.out.c_str()) != 0) {
        std::remove(tmp.c_str());
        error = "cannot rename '" + tmp + "' to '" + cfg.out + "'";
        return false;
    }
    return true;
}

}  // namespace fixpipe::trace
