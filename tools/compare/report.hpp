// The Markdown summary and the self-contained HTML report of a comparison run.
#pragma once

#include "metrics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace fpcmp {

struct SceneResult {
  std::string name, description;
  bool compared = false;   // metrics valid
  bool passed = false;
  std::string problem;     // why it failed (tolerance violations or a run error)
  Metrics metrics;
  Tolerance tolerance;
  std::string justification; // for a non-default tolerance
  std::string reference_png, fixpipe_png, diff_png; // files (may be missing after errors)
  std::optional<Metrics> softpipe_vs_llvmpipe, fixpipe_vs_softpipe;
};

struct ReportInfo {
  std::string title;            // e.g. "fixpipe vs Mesa llvmpipe"
  std::string reference_label;  // "Mesa llvmpipe" or "reference image"
  std::string mesa_version;     // GL_VERSION / GL_RENDERER line(s)
  std::string notes;            // free text shown under the title
};

// Pixel position text "(x, y) top-down" helper and the region of the errors.
std::string where_text(const Metrics &m);

std::string markdown_summary(const ReportInfo &info, const std::vector<SceneResult> &results);

// Writes the HTML (images inlined as base64 data URIs) to path via a temporary file.
bool write_html_report(const std::string &path, const ReportInfo &info, const std::vector<SceneResult> &results,
                       std::string &error);

// A PNG picture of the report (for the README): title, then the first max_rows rows in the HTML's
// initial order (worst first), each with its name, result and metrics as text and the reference |
// fixpipe | diff images scaled to fit 160 x 160, alpha 0 shown as a checkerboard.
bool write_report_png(const std::string &path, const ReportInfo &info, const std::vector<SceneResult> &results,
                      int max_rows, std::string &error);

} // namespace fpcmp
