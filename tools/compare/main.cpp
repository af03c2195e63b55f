// fixpipe-compare: cross-checks fixpipe against Mesa's llvmpipe (fixpipe issue 3).
//
//   fixpipe-compare [--scene NAME]... [--softpipe] [--out DIR]    live: both builds over the suite
//   fixpipe-compare --against-references [--scene NAME]...        fixpipe vs reference_images/ (no Mesa)
//   fixpipe-compare --update-references                           regenerate reference_images/ with Mesa
//   fixpipe-compare --images A.png B.png [--heatmap D.png]        compare two PNG files
//   fixpipe-compare --program prog.c [-- args...]                 a user's OSMesa program, both libraries
//
// Exit status: 0 all within tolerance, 1 some scene exceeds its tolerance (or a run failed),
// 2 usage or set-up error (missing program, compile error, crash of the user's program ...).
#include "image.hpp"
#include "json.hpp"
#include "metrics.hpp"
#include "process.hpp"
#include "report.hpp"

#include <cerrno>
#include <dirent.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits.h>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#ifndef FIXPIPE_COMPARE_FIXPIPE_SCENES
#define FIXPIPE_COMPARE_FIXPIPE_SCENES ""
#endif
#ifndef FIXPIPE_COMPARE_MESA_SCENES
#define FIXPIPE_COMPARE_MESA_SCENES ""
#endif
#ifndef FIXPIPE_COMPARE_REFERENCES
#define FIXPIPE_COMPARE_REFERENCES ""
#endif
#ifndef FIXPIPE_COMPARE_CAPTURE_LIB
#define FIXPIPE_COMPARE_CAPTURE_LIB ""
#endif
#ifndef FIXPIPE_COMPARE_INCLUDE_DIR
#define FIXPIPE_COMPARE_INCLUDE_DIR ""
#endif
#ifndef FIXPIPE_COMPARE_INSTALL_LIBDIR
#define FIXPIPE_COMPARE_INSTALL_LIBDIR "lib"
#endif
#ifndef FIXPIPE_COMPARE_LIB_DIR
#define FIXPIPE_COMPARE_LIB_DIR ""
#endif

using namespace fpcmp;

namespace {

const char *const kMesaEnv[][2] = {{"GALLIUM_DRIVER", "llvmpipe"}, {"GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1"}};
// Perf flags change llvmpipe's results (rules section 0): never inherited by the Mesa side.
const char *const kMesaUnset[] = {"LP_PERF", "GALLIVM_PERF", "GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE"};

struct Options {
  bool check_manifest = false, against_references = false, update_references = false, softpipe = false;
  std::vector<std::string> scenes;
  std::string out = "fixpipe-compare-out";
  std::string fixpipe_scenes, mesa_scenes, references, capture_lib, include_dir, lib_dir;
  std::string images_a, images_b, heatmap, report_png;
  std::string program;
  std::vector<std::string> program_args;
  bool have_tolerance_override = false;
  Tolerance tolerance_override;
};

void usage(std::ostream &o) {
  o << "usage:\n"
       "  fixpipe-compare [--scene NAME]... [--softpipe] [--out DIR]\n"
       "      render the scene suite with fixpipe-scenes and with fixpipe-scenes-mesa (Mesa llvmpipe,\n"
       "      GALLIUM_OVERRIDE_CPU_CAPS=sse4.1), compare, print a Markdown summary, write DIR/report.html\n"
       "  fixpipe-compare --against-references [--scene NAME]... [--out DIR]\n"
       "      compare fixpipe with the stored reference images (Mesa not needed)\n"
       "  fixpipe-compare --update-references\n"
       "      regenerate the reference images and manifest.json with Mesa\n"
       "  fixpipe-compare --check-manifest\n"
       "      check that the suite and reference_images/manifest.json list the same scenes and sizes\n"
       "  fixpipe-compare --images A.png B.png [--heatmap DIFF.png]\n"
       "  fixpipe-compare --program prog.c [--out DIR] [-- ARGS...]\n"
       "      build an OSMesa C program against Mesa and against fixpipe, run both, compare the last\n"
       "      framebuffer each bound\n"
       "options:\n"
       "  --out DIR               output directory (default ./fixpipe-compare-out)\n"
       "  --report-png FILE       also draw a PNG picture of the report's 8 worst rows (for the README)\n"
       "  --max-diff N --max-share-over1 S --max-coverage-mismatches N\n"
       "                          replace the tolerance of every compared scene (stricter checks)\n"
       "  --fixpipe-scenes PATH --mesa-scenes PATH --references DIR --capture-lib PATH\n"
       "  --fixpipe-include DIR --fixpipe-lib DIR  (defaults: the build or install tree)\n";
}

bool file_exists(const std::string &p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

bool make_dirs(const std::string &path) {
  std::string cur;
  std::stringstream ss(path);
  std::string part;
  if (!path.empty() && path[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    if (mkdir(cur.c_str(), 0777) != 0 && errno != EEXIST) return false;
  }
  return true;
}

// Removes the regular files directly inside dir.
void clear_directory(const std::string &dir) {
  if (DIR *d = opendir(dir.c_str())) {
    while (dirent *e = readdir(d)) {
      std::string p = dir + "/" + e->d_name;
      struct stat st;
      if (lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(p.c_str());
    }
    closedir(d);
  }
}

std::string exe_dir() {
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  buf[n] = 0;
  std::string p(buf);
  return p.substr(0, p.rfind('/'));
}

// First existing of: installed location relative to this executable, then the build-tree default.
std::string locate(const std::string &explicit_path, const std::string &installed_rel, const char *build_default) {
  if (!explicit_path.empty()) return explicit_path;
  std::string inst = exe_dir() + "/" + installed_rel;
  if (file_exists(inst)) return inst;
  return build_default;
}

ProcessOptions mesa_env(bool softpipe) {
  ProcessOptions o;
  for (const char *u : kMesaUnset) o.unset_env.push_back(u);
  for (const auto &kv : kMesaEnv) o.set_env.emplace_back(kv[0], kv[1]);
  if (softpipe) o.set_env[0].second = "softpipe";
  return o;
}

struct SceneInfo {
  std::string name, description;
  int width = 0, height = 0, depth_bits = 0;
};

bool list_scenes(const std::string &runner, const ProcessOptions &env, std::vector<SceneInfo> &out, std::string &error) {
  ProcessResult r = run_process({runner, "--list"}, env);
  if (!r.ok()) {
    error = runner + " --list: " + r.describe() + (r.output.empty() ? "" : "\n" + r.output);
    return false;
  }
  std::istringstream in(r.output);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string field;
    while (std::getline(ls, field, '\t')) f.push_back(field);
    if (f.size() < 5) {
      error = runner + " --list, line " + std::to_string(n) + ": expected name, width, height, depth bits, description";
      return false;
    }
    out.push_back({f[0], f[4], std::atoi(f[1].c_str()), std::atoi(f[2].c_str()), std::atoi(f[3].c_str())});
  }
  return true;
}

// Renders one scene with a runner into dir; returns "" or the failure text.
std::string render_scene(const std::string &runner, const std::string &scene, const std::string &dir,
                         const ProcessOptions &env) {
  std::string png = dir + "/" + scene + ".png";
  std::remove(png.c_str()); // never compare a stale image
  ProcessResult r = run_process({runner, "--scene", scene, "--out", dir}, env);
  if (!r.ok()) {
    std::string out = r.output;
    if (out.size() > 600) out = out.substr(0, 600) + "...";
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return runner.substr(runner.rfind('/') + 1) + " " + r.describe() + (out.empty() ? "" : ": " + out);
  }
  if (!file_exists(png)) return runner + " wrote no " + png;
  return "";
}

std::string mesa_version(const std::string &runner) {
  ProcessResult r = run_process({runner, "--info"}, mesa_env(false));
  if (!r.ok()) return "";
  std::istringstream in(r.output);
  std::string v, renderer;
  std::getline(in, v);
  std::getline(in, renderer);
  return v + " / " + renderer;
}

// ---------------------------------------------------------------------------------------------
// Manifest

struct Manifest {
  bool loaded = false;
  std::string mesa_version; // "GL_VERSION / GL_RENDERER"
  Tolerance default_tolerance;
  struct Entry {
    Tolerance tolerance;
    std::string justification;
    int width = 0, height = 0;
  };
  std::map<std::string, Entry> scenes;
};

bool read_tolerance(const Json &j, Tolerance &t, const std::string &where, std::string &error) {
  if (j.type != Json::Type::Object) {
    error = where + ": tolerance must be an object";
    return false;
  }
  for (const auto &kv : j.object) {
    if (!kv.second.is_number()) {
      error = where + ": tolerance field \"" + kv.first + "\" must be a number";
      return false;
    }
    if (kv.first == "coverage_mismatches") t.coverage_mismatches = static_cast<long>(kv.second.number);
    else if (kv.first == "share_over_1") t.share_over1 = kv.second.number;
    else if (kv.first == "max_diff") t.max_diff = static_cast<int>(kv.second.number);
    else {
      error = where + ": unknown tolerance field \"" + kv.first +
              "\" (expected coverage_mismatches, share_over_1, max_diff)";
      return false;
    }
  }
  return true;
}

bool load_manifest(const std::string &path, Manifest &m, std::string &error) {
  std::string text;
  if (!read_file(path, text)) {
    error = path + ": cannot read";
    return false;
  }
  Json j;
  std::string perr;
  if (!parse_json(text, j, perr)) {
    error = path + ", " + perr;
    return false;
  }
  if (j.type != Json::Type::Object) {
    error = path + ": expected a JSON object at the top";
    return false;
  }
  if (const Json *mesa = j.get("mesa")) {
    const Json *v = mesa->get("gl_version"), *r = mesa->get("gl_renderer");
    if (v && r && v->is_string() && r->is_string()) m.mesa_version = v->string + " / " + r->string;
  }
  if (const Json *d = j.get("default_tolerance"))
    if (!read_tolerance(*d, m.default_tolerance, path + ": default_tolerance", error)) return false;
  const Json *scenes = j.get("scenes");
  if (!scenes || scenes->type != Json::Type::Array) {
    error = path + ": expected an array \"scenes\"";
    return false;
  }
  for (const Json &s : scenes->array) {
    const Json *name = s.get("name");
    if (!name || !name->is_string()) {
      error = path + ": a scene entry has no \"name\" string";
      return false;
    }
    Manifest::Entry e;
    e.tolerance = m.default_tolerance;
    std::string where = path + ": scene " + name->string;
    if (const Json *t = s.get("tolerance"))
      if (!read_tolerance(*t, e.tolerance, where, error)) return false;
    if (const Json *jj = s.get("justification"); jj && jj->is_string()) e.justification = jj->string;
    if (!(e.tolerance == m.default_tolerance) && e.justification.empty()) {
      error = where + ": tolerance looser than the default needs a one-line \"justification\"";
      return false;
    }
    if (const Json *w = s.get("width"); w && w->is_number()) e.width = static_cast<int>(w->number);
    if (const Json *h = s.get("height"); h && h->is_number()) e.height = static_cast<int>(h->number);
    m.scenes[name->string] = e;
  }
  m.loaded = true;
  return true;
}

std::string tolerance_json(const Tolerance &t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"coverage_mismatches\": %ld, \"share_over_1\": %g, \"max_diff\": %d}",
                t.coverage_mismatches, t.share_over1, t.max_diff);
  return buf;
}

// ---------------------------------------------------------------------------------------------

int update_references(const Options &o) {
  std::vector<SceneInfo> scenes;
  std::string error;
  if (!file_exists(o.mesa_scenes)) {
    std::cerr << "fixpipe-compare: Mesa scene runner not found: '" << o.mesa_scenes
              << "' (build fixpipe-scenes-mesa; needs libosmesa6-dev)\n";
    return 2;
  }
  ProcessOptions env = mesa_env(false);
  if (!list_scenes(o.mesa_scenes, env, scenes, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  if (!make_dirs(o.references)) {
    std::cerr << "fixpipe-compare: cannot create " << o.references << "\n";
    return 2;
  }
  Manifest old;
  std::string manifest_path = o.references + "/manifest.json";
  if (file_exists(manifest_path) && !load_manifest(manifest_path, old, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  ProcessResult info = run_process({o.mesa_scenes, "--info"}, env);
  if (!info.ok()) {
    std::cerr << "fixpipe-compare: " << o.mesa_scenes << " --info: " << info.describe() << "\n";
    return 2;
  }
  std::istringstream il(info.output);
  std::string gl_version, gl_renderer, gl_vendor;
  std::getline(il, gl_version);
  std::getline(il, gl_renderer);
  std::getline(il, gl_vendor);
  // Render everything into a staging directory first: a failure leaves the old references intact.
  std::string staging = o.references + "/.staging" + std::to_string(static_cast<long>(getpid()));
  if (!make_dirs(staging)) {
    std::cerr << "fixpipe-compare: cannot create " << staging << "\n";
    return 2;
  }
  for (const auto &s : scenes) {
    std::string err = render_scene(o.mesa_scenes, s.name, staging, env);
    if (!err.empty()) {
      std::cerr << "fixpipe-compare: scene " << s.name << ": " << err << "\n";
      clear_directory(staging);
      rmdir(staging.c_str());
      return 2;
    }
  }
  std::set<std::string> names;
  for (const auto &s : scenes) {
    names.insert(s.name);
    std::string from = staging + "/" + s.name + ".png", to = o.references + "/" + s.name + ".png";
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      std::cerr << "fixpipe-compare: cannot move " << from << " to " << to << "\n";
      return 2;
    }
  }
  rmdir(staging.c_str());
  std::string j = "{\n";
  j += "  \"generator\": \"fixpipe-compare --update-references (tests/scenes, tools/compare)\",\n";
  j += "  \"mesa\": {\"gl_version\": " + json_quote(gl_version) + ", \"gl_renderer\": " + json_quote(gl_renderer) +
       ", \"gl_vendor\": " + json_quote(gl_vendor) + "},\n";
  j += "  \"environment\": {";
  for (std::size_t k = 0; k < sizeof kMesaEnv / sizeof kMesaEnv[0]; ++k)
    j += std::string(k ? ", " : "") + json_quote(kMesaEnv[k][0]) + ": " + json_quote(kMesaEnv[k][1]);
  j += "},\n  \"environment_unset\": [";
  for (std::size_t k = 0; k < sizeof kMesaUnset / sizeof kMesaUnset[0]; ++k)
    j += std::string(k ? ", " : "") + json_quote(kMesaUnset[k]);
  j += "],\n";
  j += "  \"coverage_convention\": \"alpha 0 = pixel never written (scenes clear to alpha 0, draw with alpha 1)\",\n";
  Tolerance def = old.loaded ? old.default_tolerance : Tolerance{};
  j += "  \"default_tolerance\": " + tolerance_json(def) + ",\n";
  j += "  \"scenes\": [\n";
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const auto &s = scenes[k];
    Tolerance t = def;
    std::string just = "default";
    auto it = old.scenes.find(s.name);
    if (it != old.scenes.end() && !(it->second.tolerance == def)) {
      t = it->second.tolerance; // overrides are kept; only the lead changes them, by hand
      just = it->second.justification;
    }
    j += "    {\"name\": " + json_quote(s.name) + ", \"file\": " + json_quote(s.name + ".png") +
         ", \"width\": " + std::to_string(s.width) + ", \"height\": " + std::to_string(s.height) +
         ", \"depth_bits\": " + std::to_string(s.depth_bits) + ",\n     \"description\": " + json_quote(s.description) +
         ",\n     \"tolerance\": " + tolerance_json(t) + ", \"justification\": " + json_quote(just) + "}" +
         (k + 1 < scenes.size() ? ",\n" : "\n");
  }
  j += "  ]\n}\n";
  std::string tmp = manifest_path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j;
    if (!out) {
      std::cerr << "fixpipe-compare: cannot write " << tmp << "\n";
      return 2;
    }
  }
  if (std::rename(tmp.c_str(), manifest_path.c_str()) != 0) {
    std::cerr << "fixpipe-compare: cannot write " << manifest_path << "\n";
    return 2;
  }
  for (const auto &kv : old.scenes)
    if (!names.count(kv.first))
      std::cerr << "fixpipe-compare: note: scene " << kv.first << " is no longer in the suite; remove "
                << o.references << "/" << kv.first << ".png\n";
  std::cout << "wrote " << scenes.size() << " reference images and " << manifest_path << " (" << gl_version << " / "
            << gl_renderer << ")\n";
  return 0;
}

bool compare_files(const std::string &a_png, const std::string &b_png, const std::string &heat_png, Metrics &m,
                   std::string &error) {
  Image a, b, heat;
  if (!load_png(a_png, a, error) || !load_png(b_png, b, error)) return false;
  if (!compare_images(a, b, m, heat_png.empty() ? nullptr : &heat, error)) {
    error = a_png + " vs " + b_png + ": " + error;
    return false;
  }
  if (!heat_png.empty() && !write_png(heat_png, heat, error)) return false;
  return true;
}

int run_suite(const Options &o) {
  const bool live = !o.against_references;
  if (!file_exists(o.fixpipe_scenes)) {
    std::cerr << "fixpipe-compare: fixpipe scene runner not found: '" << o.fixpipe_scenes << "'\n";
    return 2;
  }
  if (live && !file_exists(o.mesa_scenes)) {
    std::cerr << "fixpipe-compare: Mesa scene runner not found: '" << o.mesa_scenes
              << "' (build fixpipe-scenes-mesa; needs libosmesa6-dev), or use --against-references\n";
    return 2;
  }
  std::string error;
  Manifest manifest;
  std::string manifest_path = o.references + "/manifest.json";
  if (file_exists(manifest_path)) {
    if (!load_manifest(manifest_path, manifest, error)) {
      std::cerr << "fixpipe-compare: " << error << "\n";
      return 2;
    }
  } else if (!live) {
    std::cerr << "fixpipe-compare: " << manifest_path << " not found (run --update-references)\n";
    return 2;
  }
  std::vector<SceneInfo> all;
  if (!list_scenes(o.fixpipe_scenes, ProcessOptions{}, all, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  if (live) {
    // Both runners must come from the same scene sources (a stale build would compare different
    // drawings). The lists cover names, sizes, depth bits and descriptions.
    std::vector<SceneInfo> mesa_list;
    if (!list_scenes(o.mesa_scenes, mesa_env(false), mesa_list, error)) {
      std::cerr << "fixpipe-compare: " << error << "\n";
      return 2;
    }
    bool same = mesa_list.size() == all.size();
    for (std::size_t k = 0; same && k < all.size(); ++k)
      same = all[k].name == mesa_list[k].name && all[k].description == mesa_list[k].description &&
             all[k].width == mesa_list[k].width && all[k].height == mesa_list[k].height &&
             all[k].depth_bits == mesa_list[k].depth_bits;
    if (!same) {
      std::cerr << "fixpipe-compare: " << o.fixpipe_scenes << " and " << o.mesa_scenes
                << " list different scenes: rebuild both from the same tests/scenes sources\n";
      return 2;
    }
  }
  std::vector<SceneInfo> scenes;
  if (o.scenes.empty()) {
    scenes = all;
  } else {
    for (const auto &want : o.scenes) {
      bool found = false;
      for (const auto &s : all)
        if (s.name == want) scenes.push_back(s), found = true;
      if (!found) {
        std::cerr << "fixpipe-compare: no scene named '" << want << "' (fixpipe-scenes --list)\n";
        return 2;
      }
    }
  }
  const std::string ref_dir = live ? o.out + "/mesa" : o.references;
  const std::string fp_dir = o.out + "/fixpipe", diff_dir = o.out + "/diff", soft_dir = o.out + "/softpipe";
  for (const auto &d : {fp_dir, diff_dir}) {
    if (!make_dirs(d)) {
      std::cerr << "fixpipe-compare: cannot create " << d << "\n";
      return 2;
    }
  }
  if (live && !make_dirs(ref_dir)) {
    std::cerr << "fixpipe-compare: cannot create " << ref_dir << "\n";
    return 2;
  }
  if (o.softpipe && !make_dirs(soft_dir)) {
    std::cerr << "fixpipe-compare: cannot create " << soft_dir << "\n";
    return 2;
  }
  ReportInfo info;
  info.title = live ? "fixpipe vs Mesa llvmpipe" : "fixpipe vs reference images";
  info.reference_label = live ? "Mesa llvmpipe" : "reference (Mesa)";
  if (live) {
    info.mesa_version = mesa_version(o.mesa_scenes);
    if (manifest.loaded && !manifest.mesa_version.empty() && info.mesa_version != manifest.mesa_version) {
      std::string notice = "NOTICE: the installed Mesa (" + info.mesa_version +
                           ") differs from the one the reference images were made with (" + manifest.mesa_version +
                           "); differences may come from Mesa, not from fixpipe.";
      std::cout << notice << "\n";
      info.notes = notice;
    }
  } else {
    info.mesa_version = manifest.mesa_version + " (from " + manifest_path + ")";
  }
  std::vector<SceneResult> results;
  bool all_ok = true;
  for (const auto &s : scenes) {
    SceneResult r;
    r.name = s.name;
    r.description = s.description;
    auto it = manifest.scenes.find(s.name);
    r.tolerance = it != manifest.scenes.end() ? it->second.tolerance : manifest.default_tolerance;
    if (it != manifest.scenes.end() && !(it->second.tolerance == manifest.default_tolerance))
      r.justification = it->second.justification;
    if (o.have_tolerance_override) {
      r.tolerance = o.tolerance_override;
      r.justification.clear();
    }
    r.reference_png = ref_dir + "/" + s.name + ".png";
    r.fixpipe_png = fp_dir + "/" + s.name + ".png";
    r.diff_png = diff_dir + "/" + s.name + ".png";
    std::remove(r.diff_png.c_str());
    std::string err;
    if (live) {
      err = render_scene(o.mesa_scenes, s.name, ref_dir, mesa_env(false));
      if (!err.empty()) r.reference_png.clear();
    } else if (it == manifest.scenes.end() || !file_exists(r.reference_png)) {
      err = "no reference image " + r.reference_png + " in the manifest (run fixpipe-compare --update-references)";
      r.reference_png.clear();
    }
    std::string ferr = render_scene(o.fixpipe_scenes, s.name, fp_dir, ProcessOptions{});
    if (!ferr.empty()) {
      r.fixpipe_png.clear();
      err = err.empty() ? ferr : err + "; " + ferr;
    }
    if (err.empty() && compare_files(r.reference_png, r.fixpipe_png, r.diff_png, r.metrics, err)) {
      r.compared = true;
      r.passed = within(r.metrics, r.tolerance, r.problem);
    } else {
      r.problem = err;
      r.diff_png.clear();
    }
    if (o.softpipe) {
      std::string serr = render_scene(o.mesa_scenes, s.name, soft_dir, mesa_env(true));
      Metrics sm;
      std::string soft_png = soft_dir + "/" + s.name + ".png";
      if (serr.empty() && !r.reference_png.empty() && compare_files(r.reference_png, soft_png, "", sm, serr))
        r.softpipe_vs_llvmpipe = sm;
      if (serr.empty() && !r.fixpipe_png.empty() && compare_files(soft_png, r.fixpipe_png, "", sm, serr))
        r.fixpipe_vs_softpipe = sm;
      if (!serr.empty()) std::cerr << "fixpipe-compare: softpipe, scene " << s.name << ": " << serr << "\n";
    }
    all_ok = all_ok && r.passed;
    results.push_back(r);
  }
  std::string md = markdown_summary(info, results);
  std::cout << md;
  {
    std::ofstream mdf(o.out + "/summary.md");
    mdf << md;
  }
  std::string html = o.out + "/report.html";
  if (!write_html_report(html, info, results, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  std::cout << "\nHTML report: " << html << "\n";
  if (!o.report_png.empty()) {
    if (!write_report_png(o.report_png, info, results, 8, error)) {
      std::cerr << "fixpipe-compare: " << error << "\n";
      return 2;
    }
    std::cout << "report picture: " << o.report_png << "\n";
  }
  return all_ok ? 0 : 1;
}

// The suite and the manifest list the same scenes, and each reference PNG has the scene's size.
int check_manifest(const Options &o) {
  std::string error;
  Manifest manifest;
  std::string manifest_path = o.references + "/manifest.json";
  if (!load_manifest(manifest_path, manifest, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  std::vector<SceneInfo> scenes;
  if (!list_scenes(o.fixpipe_scenes, ProcessOptions{}, scenes, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  int problems = 0;
  std::set<std::string> names;
  for (const auto &s : scenes) {
    names.insert(s.name);
    auto it = manifest.scenes.find(s.name);
    if (it == manifest.scenes.end()) {
      std::cout << "scene " << s.name << ": not in " << manifest_path << " (run fixpipe-compare --update-references)\n";
      ++problems;
      continue;
    }
    Image im;
    std::string png = o.references + "/" + s.name + ".png";
    if (!load_png(png, im, error)) {
      std::cout << "scene " << s.name << ": " << error << "\n";
      ++problems;
    } else if (im.width != s.width || im.height != s.height || it->second.width != s.width ||
               it->second.height != s.height) {
      std::cout << "scene " << s.name << ": suite size " << s.width << "x" << s.height << ", manifest "
                << it->second.width << "x" << it->second.height << ", image " << im.width << "x" << im.height << "\n";
      ++problems;
    }
  }
  for (const auto &kv : manifest.scenes)
    if (!names.count(kv.first)) {
      std::cout << "manifest scene " << kv.first << ": not in the suite\n";
      ++problems;
    }
  std::cout << scenes.size() << " scenes, " << manifest.scenes.size() << " manifest entries, " << problems
            << " problems\n";
  return problems ? 1 : 0;
}

int compare_two(const Options &o) {
  Metrics m;
  std::string error;
  if (!compare_files(o.images_a, o.images_b, o.heatmap, m, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  SceneResult r;
  r.name = o.images_a + " vs " + o.images_b;
  r.compared = true;
  r.metrics = m;
  r.tolerance = o.have_tolerance_override ? o.tolerance_override : Tolerance{};
  r.passed = within(m, r.tolerance, r.problem);
  ReportInfo info;
  info.title = "image comparison";
  std::cout << markdown_summary(info, {r});
  return r.passed ? 0 : 1;
}

// ---------------------------------------------------------------------------------------------
// --program

int run_program(const Options &o) {
  if (!file_exists(o.program)) {
    std::cerr << "fixpipe-compare: program source '" << o.program << "' not found\n";
    return 2;
  }
  if (!file_exists(o.capture_lib)) {
    std::cerr << "fixpipe-compare: capture library not found: '" << o.capture_lib << "'\n";
    return 2;
  }
  char abs_src[PATH_MAX];
  if (!realpath(o.program.c_str(), abs_src)) {
    std::cerr << "fixpipe-compare: cannot resolve '" << o.program << "'\n";
    return 2;
  }
  if (!make_dirs(o.out)) {
    std::cerr << "fixpipe-compare: cannot create " << o.out << "\n";
    return 2;
  }
  char abs_out[PATH_MAX];
  if (!realpath(o.out.c_str(), abs_out)) return 2;
  const std::string out = abs_out;
  const char *cc_env = std::getenv("CC");
  const std::string cc = cc_env && *cc_env ? cc_env : "cc";

  // Compile flags for each library.
  std::vector<std::string> fp_flags, mesa_flags;
  if (!o.include_dir.empty() && !o.lib_dir.empty() && file_exists(o.lib_dir)) {
    fp_flags = {"-I" + o.include_dir, "-L" + o.lib_dir, "-Wl,-rpath," + o.lib_dir, "-lfixpipe", "-lm"};
  } else {
    ProcessResult pc = run_process({"pkg-config", "--cflags", "--libs", "fixpipe"}, ProcessOptions{});
    if (!pc.ok()) {
      std::cerr << "fixpipe-compare: cannot find fixpipe (no build tree and pkg-config fixpipe failed)\n";
      return 2;
    }
    fp_flags = split_words(pc.output);
    fp_flags.push_back("-lm");
  }
  ProcessResult pm = run_process({"pkg-config", "--cflags", "--libs", "osmesa", "glu"}, ProcessOptions{});
  if (!pm.ok()) {
    std::cerr << "fixpipe-compare: pkg-config osmesa glu failed: Mesa's libOSMesa and GLU (libosmesa6-dev, "
                 "libglu1-mesa-dev) are needed for --program\n";
    return 2;
  }
  mesa_flags = split_words(pm.output);
  mesa_flags.push_back("-lm");

  // A GLUT program links fixpipe's headless GLUT, built on each library (fixpipe-glut and
  // fixpipe-glut-mesa), and writes its own PNG (FIXPIPE_GLUT_OUTPUT) instead of being captured.
  std::string source_text;
  {
    std::ifstream in(abs_src);
    std::ostringstream ss;
    ss << in.rdbuf();
    source_text = ss.str();
  }
  const bool glut = source_text.find("GL/glut.h") != std::string::npos;
  if (glut) {
    for (const std::string &dir : {o.lib_dir, o.lib_dir + "/glut"}) {
      for (auto *flags : {&fp_flags, &mesa_flags}) {
        flags->push_back("-L" + dir);
        flags->push_back("-Wl,-rpath," + dir);
      }
    }
    fp_flags.push_back("-lfixpipe-glut");
    mesa_flags.push_back("-lfixpipe-glut-mesa");
  }

  struct Side {
    std::string label, exe, png, dir;
    std::vector<std::string> flags;
    ProcessOptions env;
  };
  Side sides[2] = {{"mesa", out + "/program-mesa", out + "/program-mesa.png", out + "/run-mesa", mesa_flags, mesa_env(false)},
                   {"fixpipe", out + "/program-fixpipe", out + "/program-fixpipe.png", out + "/run-fixpipe", fp_flags, {}}};
  for (Side &s : sides) {
    std::vector<std::string> cmd = {cc, "-std=gnu99", abs_src, "-o", s.exe};
    cmd.insert(cmd.end(), s.flags.begin(), s.flags.end());
    std::remove(s.exe.c_str());
    ProcessResult r = run_process(cmd, ProcessOptions{});
    if (!r.ok()) {
      std::cerr << "fixpipe-compare: compiling " << o.program << " against " << s.label << " failed ("
                << r.describe() << "):\n" << r.output;
      std::string line;
      for (const auto &a : cmd) line += a + " ";
      std::cerr << "command: " << line << "\n";
      return 2;
    }
  }
  for (Side &s : sides) {
    make_dirs(s.dir);
    clear_directory(s.dir); // files of an earlier run must not pass for this run's output
    std::remove(s.png.c_str());
    std::vector<std::string> cmd = {s.exe};
    cmd.insert(cmd.end(), o.program_args.begin(), o.program_args.end());
    s.env.cwd = s.dir;
    if (glut) {
      s.env.set_env.emplace_back("FIXPIPE_GLUT_OUTPUT", s.png);
    } else {
      s.env.set_env.emplace_back("LD_PRELOAD", o.capture_lib);
      s.env.set_env.emplace_back("FIXPIPE_CAPTURE_PNG", s.png);
    }
    ProcessResult r = run_process(cmd, s.env);
    if (!r.ok()) {
      std::cerr << "fixpipe-compare: the program built against " << s.label << " failed: " << r.describe()
                << "\n" << r.output;
      return 2;
    }
    if (!file_exists(s.png)) {
      std::cerr << "fixpipe-compare: the program built against " << s.label
                << " bound no framebuffer that could be captured (it must call OSMesaMakeCurrent with "
                   "GL_UNSIGNED_BYTE and then glFinish, glFlush or OSMesaDestroyContext)\n" << r.output;
      return 2;
    }
  }
  SceneResult r;
  r.name = o.program;
  r.description = "last framebuffer bound by the program";
  r.reference_png = sides[0].png;
  r.fixpipe_png = sides[1].png;
  r.diff_png = out + "/program-diff.png";
  r.tolerance = o.have_tolerance_override ? o.tolerance_override : Tolerance{};
  std::string error;
  if (!compare_files(r.reference_png, r.fixpipe_png, r.diff_png, r.metrics, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 1;
  }
  r.compared = true;
  r.passed = within(r.metrics, r.tolerance, r.problem);
  ReportInfo info;
  info.title = "fixpipe vs Mesa llvmpipe: " + o.program;
  info.reference_label = "Mesa llvmpipe";
  info.mesa_version = file_exists(o.mesa_scenes) ? mesa_version(o.mesa_scenes) : "";
  std::cout << markdown_summary(info, {r});
  std::string html = out + "/report.html";
  if (!write_html_report(html, info, {r}, error)) {
    std::cerr << "fixpipe-compare: " << error << "\n";
    return 2;
  }
  std::cout << "\nHTML report: " << html << "\n";
  return r.passed ? 0 : 1;
}

} // namespace

int main(int argc, char **argv) {
  Options o;
  auto need = [&](int &i, const char *opt) -> std::string {
    if (i + 1 >= argc) {
      std::cerr << "fixpipe-compare: " << opt << " needs a value\n";
      std::exit(2);
    }
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(std::cout);
      return 0;
    } else if (a == "--scene") o.scenes.push_back(need(i, "--scene"));
    else if (a == "--out") o.out = need(i, "--out");
    else if (a == "--softpipe") o.softpipe = true;
    else if (a == "--against-references") o.against_references = true;
    else if (a == "--update-references") o.update_references = true;
    else if (a == "--check-manifest") o.check_manifest = true;
    else if (a == "--fixpipe-scenes") o.fixpipe_scenes = need(i, "--fixpipe-scenes");
    else if (a == "--mesa-scenes") o.mesa_scenes = need(i, "--mesa-scenes");
    else if (a == "--references") o.references = need(i, "--references");
    else if (a == "--capture-lib") o.capture_lib = need(i, "--capture-lib");
    else if (a == "--fixpipe-include") o.include_dir = need(i, "--fixpipe-include");
    else if (a == "--fixpipe-lib") o.lib_dir = need(i, "--fixpipe-lib");
    else if (a == "--heatmap") o.heatmap = need(i, "--heatmap");
    else if (a == "--report-png") o.report_png = need(i, "--report-png");
    else if (a == "--images") {
      o.images_a = need(i, "--images");
      o.images_b = need(i, "--images");
    } else if (a == "--program") o.program = need(i, "--program");
    else if (a == "--max-diff" || a == "--max-share-over1" || a == "--max-coverage-mismatches") {
      std::string v = need(i, a.c_str());
      char *end = nullptr;
      double d = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || d < 0) {
        std::cerr << "fixpipe-compare: " << a << " expects a non-negative number, got '" << v << "'\n";
        return 2;
      }
      o.have_tolerance_override = true;
      if (a == "--max-diff") o.tolerance_override.max_diff = static_cast<int>(d);
      else if (a == "--max-share-over1") o.tolerance_override.share_over1 = d;
      else o.tolerance_override.coverage_mismatches = static_cast<long>(d);
    } else if (a == "--") {
      for (++i; i < argc; ++i) o.program_args.push_back(argv[i]);
    } else {
      std::cerr << "fixpipe-compare: unexpected argument '" << a << "'\n";
      usage(std::cerr);
      return 2;
    }
  }
  if (!o.program_args.empty() && o.program.empty()) {
    std::cerr << "fixpipe-compare: arguments after -- need --program\n";
    return 2;
  }
  o.fixpipe_scenes = locate(o.fixpipe_scenes, "../libexec/fixpipe/fixpipe-scenes", FIXPIPE_COMPARE_FIXPIPE_SCENES);
  o.mesa_scenes = locate(o.mesa_scenes, "../libexec/fixpipe/fixpipe-scenes-mesa", FIXPIPE_COMPARE_MESA_SCENES);
  o.references = locate(o.references, "../share/fixpipe/reference_images", FIXPIPE_COMPARE_REFERENCES);
  o.capture_lib = locate(o.capture_lib, "../libexec/fixpipe/libfixpipe-capture.so", FIXPIPE_COMPARE_CAPTURE_LIB);
  if (o.include_dir.empty() && o.lib_dir.empty()) {
    // Installed: ../include and ../<libdir> next to bin/; else the build tree; else pkg-config.
    std::string prefix = exe_dir() + "/..";
    if (file_exists(prefix + "/include/GL/osmesa.h") &&
        file_exists(prefix + "/" FIXPIPE_COMPARE_INSTALL_LIBDIR "/libfixpipe.so")) {
      o.include_dir = prefix + "/include";
      o.lib_dir = prefix + "/" FIXPIPE_COMPARE_INSTALL_LIBDIR;
    } else {
      o.include_dir = FIXPIPE_COMPARE_INCLUDE_DIR;
      o.lib_dir = FIXPIPE_COMPARE_LIB_DIR;
    }
  }
  if (!o.images_a.empty()) return compare_two(o);
  if (!o.program.empty()) return run_program(o);
  if (o.update_references) return update_references(o);
  if (o.check_manifest) return check_manifest(o);
  return run_suite(o);
}
