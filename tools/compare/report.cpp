#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include <stb_easy_font.h>

namespace fpcmp {

namespace {

std::string fmt(const char *f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string psnr_text(double p) { return std::isinf(p) ? std::string("inf") : fmt("%.2f", p); }

std::string html_escape(const std::string &s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string img_tag(const std::string &path, const std::string &alt) {
  std::string bytes;
  if (path.empty() || !read_file(path, bytes)) return "<div class=\"missing\">(no image)</div>";
  return "<img alt=\"" + html_escape(alt) + "\" src=\"data:image/png;base64," + base64(bytes) + "\">";
}

// Initial order of the report: worst first (failures, then share > 1 level, then max difference).
std::vector<const SceneResult *> worst_first(const std::vector<SceneResult> &results) {
  std::vector<const SceneResult *> order;
  for (const auto &r : results) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const SceneResult *a, const SceneResult *b) {
    if (a->passed != b->passed) return !a->passed;
    if (a->metrics.over1 != b->metrics.over1) return a->metrics.over1 > b->metrics.over1;
    return a->metrics.max_diff > b->metrics.max_diff;
  });
  return order;
}

void fill_rect(Image &im, int x0, int y0, int x1, int y1, const std::uint8_t c[3]) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, im.width), y1 = std::min(y1, im.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t *p = im.at(x, y);
      p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
    }
}

// Text with stb_easy_font: its quads are axis-aligned, filled here at integer scale.
void draw_text(Image &im, int x, int y, const std::string &text, int scale, const std::uint8_t c[3]) {
  static float quads[4 * 4 * 2000];
  std::string t = text;
  int n = stb_easy_font_print(0.0f, 0.0f, t.data(), nullptr, quads, sizeof quads);
  for (int q = 0; q < n; ++q) {
    const float *v = quads + q * 16; // 4 vertices of x, y, z, colour (16 bytes each)
    int qx0 = static_cast<int>(v[0]), qy0 = static_cast<int>(v[1]);
    int qx1 = static_cast<int>(v[8]), qy1 = static_cast<int>(v[9]);
    fill_rect(im, x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, c);
  }
}

void blit_scaled(Image &dst, int x0, int y0, const Image &src, int box) {
  int scale_num = box, scale_den = std::max(src.width, src.height);
  int w = src.width * scale_num / scale_den, h = src.height * scale_num / scale_den;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t *s = src.at(x * scale_den / scale_num, y * scale_den / scale_num);
      std::uint8_t *d = dst.at(x0 + x, y0 + y);
      if (s[3] == 0) {
        std::uint8_t g = (((x >> 3) + (y >> 3)) & 1) ? 190 : 235;
        d[0] = d[1] = d[2] = g;
      } else {
        d[0] = s[0], d[1] = s[1], d[2] = s[2];
      }
      d[3] = 255;
    }
}

} // namespace

bool write_report_png(const std::string &path, const ReportInfo &info, const std::vector<SceneResult> &results,
                      int max_rows, std::string &error) {
  const std::vector<const SceneResult *> order = worst_first(results);
  const int rows = std::min<int>(max_rows, static_cast<int>(order.size()));
  const int box = 160, pad = 8, text_w = 360, header = 64, row_h = box + 2 * pad;
  const int width = text_w + 3 * (box + pad) + pad, height = header + rows * row_h + pad;
  Image im(width, height);
  const std::uint8_t bg[3] = {250, 250, 250}, ink[3] = {30, 30, 30}, grey[3] = {110, 110, 110};
  const std::uint8_t red[3] = {200, 40, 40}, green[3] = {40, 150, 60}, rule[3] = {210, 210, 210};
  fill_rect(im, 0, 0, width, height, bg);
  int passed = 0;
  for (const auto &r : results) passed += r.passed;
  draw_text(im, pad, pad, info.title + ": " + std::to_string(passed) + " of " + std::to_string(results.size()) +
                              " scenes within tolerance", 2, ink);
  if (!info.mesa_version.empty()) draw_text(im, pad, pad + 22, "Mesa: " + info.mesa_version, 1, grey);
  const char *cols[3] = {nullptr, "fixpipe", "diff"};
  for (int c = 0; c < 3; ++c)
    draw_text(im, text_w + c * (box + pad), header - 16, c == 0 ? info.reference_label : cols[c], 1, ink);
  for (int i = 0; i < rows; ++i) {
    const SceneResult &r = *order[i];
    int y = header + i * row_h;
    fill_rect(im, 0, y, width, y + 1, rule);
    fill_rect(im, 0, y + 1, 6, y + row_h, r.passed ? green : red);
    draw_text(im, pad + 4, y + pad, r.name, 2, ink);
    draw_text(im, pad + 4, y + pad + 22, r.passed ? "pass" : "FAIL", 2, r.passed ? green : red);
    if (r.compared) {
      const Metrics &m = r.metrics;
      draw_text(im, pad + 4, y + pad + 46,
                "max diff " + std::to_string(m.max_diff) + "   PSNR " + psnr_text(m.psnr) + " dB", 1, ink);
      draw_text(im, pad + 4, y + pad + 60,
                "differing " + fmt("%.3f%%", 100.0 * m.share_differing()) + "   >1: " +
                    fmt("%.3f%%", 100.0 * m.share_over1()) + "   >8: " + fmt("%.3f%%", 100.0 * m.share_over8()),
                1, ink);
      draw_text(im, pad + 4, y + pad + 74, "coverage mismatches " + std::to_string(m.coverage_mismatches), 1, ink);
    } else {
      draw_text(im, pad + 4, y + pad + 46, r.problem.substr(0, 60), 1, red);
    }
    const std::string *pngs[3] = {&r.reference_png, &r.fixpipe_png, &r.diff_png};
    for (int c = 0; c < 3; ++c) {
      Image src;
      std::string err;
      if (!pngs[c]->empty() && load_png(*pngs[c], src, err) && src.width > 0 && src.height > 0)
        blit_scaled(im, text_w + c * (box + pad), y + pad, src, box);
    }
  }
  return write_png(path, im, error);
}

std::string where_text(const Metrics &m) {
  if (m.first_x < 0) return "-";
  char buf[200];
  std::snprintf(buf, sizeof buf, "x %d..%d, y %d..%d (top-down); first (%d,%d): %d,%d,%d,%d vs %d,%d,%d,%d",
                m.bbox_x0, m.bbox_x1, m.bbox_y0, m.bbox_y1, m.first_x, m.first_y, m.first_a[0], m.first_a[1],
                m.first_a[2], m.first_a[3], m.first_b[0], m.first_b[1], m.first_b[2], m.first_b[3]);
  return buf;
}

std::string markdown_summary(const ReportInfo &info, const std::vector<SceneResult> &results) {
  std::string s = "## " + info.title + "\n\n";
  if (!info.mesa_version.empty()) s += "Mesa: " + info.mesa_version + "\n\n";
  if (!info.notes.empty()) s += info.notes + "\n\n";
  bool soft = false;
  for (const auto &r : results) soft = soft || r.softpipe_vs_llvmpipe.has_value();
  s += "| scene | result | max diff | differing | > 1 level | > 8 levels | PSNR dB | coverage mismatches |";
  if (soft) s += " softpipe vs llvmpipe > 1 | fixpipe vs softpipe > 1 |";
  s += " where |\n|---|---|---:|---:|---:|---:|---:|---:|";
  if (soft) s += "---:|---:|";
  s += "---|\n";
  int passed = 0;
  for (const auto &r : results) {
    passed += r.passed;
    s += "| " + r.name + " | " + (r.passed ? "pass" : "**FAIL**");
    if (!r.compared) {
      s += " | | | | | | |";
      if (soft) s += " | |";
      s += " " + r.problem + " |\n";
      continue;
    }
    const Metrics &m = r.metrics;
    s += " | " + std::to_string(m.max_diff) + " | " + fmt("%.3f%%", 100.0 * m.share_differing()) + " | " +
         fmt("%.3f%%", 100.0 * m.share_over1()) + " | " + fmt("%.3f%%", 100.0 * m.share_over8()) + " | " +
         psnr_text(m.psnr) + " | " + std::to_string(m.coverage_mismatches) + " |";
    // (appended piecewise: GCC 12 gives a false -Wrestrict on `" " + std::string` chains)
    if (soft) {
      s += ' ';
      s += r.softpipe_vs_llvmpipe ? fmt("%.3f%%", 100.0 * r.softpipe_vs_llvmpipe->share_over1()) : "-";
      s += " | ";
      s += r.fixpipe_vs_softpipe ? fmt("%.3f%%", 100.0 * r.fixpipe_vs_softpipe->share_over1()) : "-";
      s += " |";
    }
    s += ' ';
    if (!r.passed) {
      s += r.problem;
      s += "; ";
    }
    s += where_text(m);
    s += " |\n";
  }
  s += "\n" + std::to_string(passed) + " of " + std::to_string(results.size()) + " scenes within tolerance.\n";
  return s;
}

bool write_html_report(const std::string &path, const ReportInfo &info, const std::vector<SceneResult> &results,
                       std::string &error) {
  std::string h;
  h += "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html_escape(info.title) + "</title>\n";
  h += R"(<style>
body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}
table{border-collapse:collapse}
th,td{border:1px solid #ccc;padding:4px 6px;vertical-align:top;font-size:13px}
th{background:#eee;cursor:pointer;user-select:none}
th:hover{background:#ddd}
td.num{text-align:right;font-variant-numeric:tabular-nums}
tr.fail td.res{background:#f8c8c8;font-weight:bold}
tr.pass td.res{background:#c8ecc8}
img{image-rendering:pixelated;max-width:256px;border:1px solid #999;
 background:repeating-conic-gradient(#bbb 0 25%,#eee 0 50%) 0 0/16px 16px}
.legend span{display:inline-block;width:1em;height:1em;border:1px solid #888;vertical-align:middle;margin:0 .3em 0 1em}
.small{font-size:12px;color:#555;max-width:28em}
.missing{color:#a00}
</style>
<script>
function sortBy(col, numeric){
  const tb=document.getElementById('rows'); const rows=[...tb.rows];
  const th=document.querySelectorAll('th')[col]; const dir=th.dataset.dir==='asc'?'desc':'asc';
  document.querySelectorAll('th').forEach(t=>delete t.dataset.dir); th.dataset.dir=dir;
  rows.sort((a,b)=>{let x=a.cells[col].dataset.v??a.cells[col].textContent, y=b.cells[col].dataset.v??b.cells[col].textContent;
    if(numeric){x=parseFloat(x);y=parseFloat(y);} const c=x<y?-1:x>y?1:0; return dir==='asc'?c:-c;});
  rows.forEach(r=>tb.appendChild(r));
}
</script></head><body>
)";
  h += "<h1>" + html_escape(info.title) + "</h1>\n";
  if (!info.mesa_version.empty()) h += "<p>Mesa: " + html_escape(info.mesa_version) + "</p>\n";
  if (!info.notes.empty()) h += "<p>" + html_escape(info.notes) + "</p>\n";
  int passed = 0;
  for (const auto &r : results) passed += r.passed;
  h += "<p><b>" + std::to_string(passed) + " of " + std::to_string(results.size()) +
       " scenes within tolerance.</b> Click a column header to sort (the table starts sorted by error).</p>\n";
  h += "<p class=\"legend\">Diff map:<span style=\"background:#000\"></span>untouched by both"
       "<span style=\"background:#555\"></span>identical<span style=\"background:#005aff\"></span>1 level"
       "<span style=\"background:#00dcdc\"></span>2 levels<span style=\"background:#ffdc00\"></span>3-8 levels"
       "<span style=\"background:#f00\"></span>&gt; 8 levels<span style=\"background:#f0f\"></span>coverage mismatch"
       " &nbsp; Checkerboard = alpha 0 (never touched).</p>\n";
  h += "<table><thead><tr>";
  const char *heads[] = {"scene", "result", "max diff", "differing %", "&gt; 1 level %", "&gt; 8 levels %",
                         "PSNR dB", "coverage mismatches", nullptr};
  const bool numeric[] = {false, false, true, true, true, true, true, true};
  int col = 0;
  for (; heads[col]; ++col)
    h += "<th onclick=\"sortBy(" + std::to_string(col) + "," + (numeric[col] ? "true" : "false") + ")\">" +
         heads[col] + "</th>";
  h += "<th>" + html_escape(info.reference_label) + "</th><th>fixpipe</th><th>diff</th></tr></thead>\n<tbody id=\"rows\">\n";
  const std::vector<const SceneResult *> order = worst_first(results);
  for (const SceneResult *rp : order) {
    const SceneResult &r = *rp;
    const Metrics &m = r.metrics;
    h += std::string("<tr class=\"") + (r.passed ? "pass" : "fail") + "\">";
    h += "<td><b>" + html_escape(r.name) + "</b><div class=\"small\">" + html_escape(r.description) + "</div>";
    if (!r.justification.empty())
      h += "<div class=\"small\">tolerance override: " + html_escape(r.justification) + "</div>";
    if (r.softpipe_vs_llvmpipe)
      h += "<div class=\"small\">softpipe vs llvmpipe &gt;1: " + fmt("%.3f%%", 100.0 * r.softpipe_vs_llvmpipe->share_over1()) +
           (r.fixpipe_vs_softpipe ? "; fixpipe vs softpipe &gt;1: " + fmt("%.3f%%", 100.0 * r.fixpipe_vs_softpipe->share_over1()) : "") +
           "</div>";
    h += "</td>";
    h += std::string("<td class=\"res\" data-v=\"") + (r.passed ? "1" : "0") + "\">" + (r.passed ? "pass" : "FAIL");
    if (!r.passed) h += "<div class=\"small\">" + html_escape(r.problem) + "</div>";
    if (r.compared && m.first_x >= 0) h += "<div class=\"small\">" + html_escape(where_text(m)) + "</div>";
    h += "</td>";
    if (r.compared) {
      h += "<td class=\"num\">" + std::to_string(m.max_diff) + "</td>";
      h += "<td class=\"num\">" + fmt("%.3f", 100.0 * m.share_differing()) + "</td>";
      h += "<td class=\"num\">" + fmt("%.3f", 100.0 * m.share_over1()) + "</td>";
      h += "<td class=\"num\">" + fmt("%.3f", 100.0 * m.share_over8()) + "</td>";
      h += "<td class=\"num\" data-v=\"" + (std::isinf(m.psnr) ? std::string("1e9") : fmt("%.4f", m.psnr)) + "\">" +
           psnr_text(m.psnr) + "</td>";
      h += "<td class=\"num\">" + std::to_string(m.coverage_mismatches) + "</td>";
    } else {
      for (int k = 0; k < 6; ++k) h += "<td class=\"num\" data-v=\"1e9\">-</td>";
    }
    h += "<td>" + img_tag(r.reference_png, info.reference_label) + "</td><td>" + img_tag(r.fixpipe_png, "fixpipe") +
         "</td><td>" + img_tag(r.diff_png, "diff") + "</td></tr>\n";
  }
  h += "</tbody></table>\n</body></html>\n";
  std::string tmp = path + ".tmp" + std::to_string(static_cast<long>(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary);
    out << h;
    if (!out) {
      error = path + ": cannot write";
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = path + ": cannot rename into place";
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

} // namespace fpcmp
