// The mission report: one self-contained HTML file per run (report.html in the run directory) or
// for several runs side by side (`romie report RUNDIR... --out FILE.html`). No network, no
// script: frames are embedded as data: URLs and plots are inline SVG, so it opens by double-click
// and prints. Built from the run directory's files alone. Also summary.md, a few KiB for CI pages.
#pragma once

#include <string>
#include <vector>

namespace romie::sim {

// throws InputError naming the file (and line) when the run directory is missing or damaged
std::string run_report_html(const std::string& run_dir);
std::string comparison_report_html(const std::vector<std::string>& run_dirs);
std::string summary_markdown(const std::string& run_dir);
// the reports' one style sheet (a <style> element)
const char* report_style();

}  // namespace romie::sim
