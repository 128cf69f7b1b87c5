#include "sim/report/suite_report.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/base64.h"
#include "common/text_file.h"
#include "sim/report/html_report.h"
#include "sim/report/svg_plot.h"

namespace romie::sim {

namespace {

namespace fs = std::filesystem;
using svg::escape;

const char* label(CheckStatus s) {
  switch (s) {
    case CheckStatus::Passed: return "PASS";
    case CheckStatus::Failed: return "FAIL";
    default: return "ERROR";
  }
}

// what went wrong, in a line each: the verdicts that did not hold, or the error
std::vector<std::string> problems(const ScenarioResult& r) {
  std::vector<std::string> out;
  if (r.is_error()) out.push_back(std::string(to_string(r.status)) + ": " + r.error);
  for (const Verdict& v : r.verdicts)
    if (!v.ok()) out.push_back(verdict_text(v));
  return out;
}

std::string seconds(double s) {
  char out[32];
  std::snprintf(out, sizeof out, "%.1f", s);
  return out;
}

// the run's overview frame of its end, as a data: URL; "" when it has none
std::string end_frame(const std::string& run_dir) {
  const std::string index = run_dir + "/frames/frames.json";
  std::error_code ec;
  if (run_dir.empty() || !fs::exists(index, ec)) return "";
  const nlohmann::json frames = nlohmann::json::parse(read_text_file(index), nullptr, false);
  if (!frames.is_array()) return "";
  std::string file;
  for (const nlohmann::json& f : frames)
    if (f.is_object() && f.value("kind", "") == "end" && f.value("camera", "") == "overview") file = f.value("file", "");
  if (file.empty() || !fs::exists(run_dir + "/" + file, ec)) return "";
  return "data:image/png;base64," + base64_of(read_text_file(run_dir + "/" + file));
}

}  // namespace

std::string suite_report_html(const std::vector<ScenarioResult>& results, const std::string& romie, const std::string& report_dir) {
  const int code = exit_code(results);
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>ROMIE suite: " << escape(totals_line(results)) << "</title>"
    << report_style() << "</head><body>";
  h << "<h1>Scenario suite <span class=\"badge " << (code == 0 ? "pass\">PASS" : "fail\">FAIL") << "</span></h1>";
  h << "<p>" << escape(totals_line(results)) << " (exit code " << code << "), romie " << escape(romie) << ".</p>";
  h << "<table><tr><th>#</th><th>scenario</th><th>result</th><th>drilled</th><th>skipped</th><th>collisions</th><th>simulated (s)</th>"
       "<th>wall (s)</th><th>seed</th><th>what failed</th></tr>";
  for (const ScenarioResult& r : results) {
    const std::string report = r.run_directory.empty() ? "" : r.run_directory + "/report.html";
    std::error_code ec;
    std::string name = escape(r.name);
    if (!report.empty() && fs::exists(report, ec)) {
      const fs::path rel = fs::relative(fs::absolute(report, ec), fs::absolute(report_dir, ec), ec);
      if (!ec && !rel.empty()) name = "<a href=\"" + escape(rel.generic_string()) + "\">" + name + "</a>";
    }
    const bool ran = !r.is_error();
    h << "<tr class=\"" << (r.status == CheckStatus::Passed ? "pass" : "fail") << "\"><td class=\"num\">" << r.index + 1 << "</td><td>" << name
      << "<br><code>" << escape(r.path) << "</code></td><td>" << label(r.status) << "</td>";
    if (ran)
      h << "<td class=\"num\">" << r.drill_stops << " / " << r.sites_total << "</td><td class=\"num\">" << r.sites_skipped << "</td><td class=\"num\">"
        << r.collisions << "</td><td class=\"num\">" << seconds(r.sim_time_s) << "</td><td class=\"num\">" << seconds(r.wall_time_s)
        << "</td><td class=\"num\">" << r.seed << "</td>";
    else
      h << "<td colspan=\"6\">-</td>";
    h << "<td>";
    for (const std::string& p : problems(r)) h << escape(p) << "<br>";
    h << "</td></tr>";
  }
  h << "</table>";
  std::ostringstream figures;
  for (const ScenarioResult& r : results) {
    const std::string img = end_frame(r.run_directory);
    if (!img.empty())
      figures << "<figure><img alt=\"" << escape(r.name) << " at its end\" src=\"" << img << "\"><figcaption>" << escape(r.name) << " ("
              << label(r.status) << ") at its end</figcaption></figure>";
  }
  h << "<h2>Each run at its end</h2>";
  if (figures.str().empty()) h << "<p>The suite ran without frames; <code>romie check --render</code> draws them (or <code>romie render</code> a run directory).</p>";
  h << figures.str() << "</body></html>\n";
  return h.str();
}

std::string suite_summary_markdown(const std::vector<ScenarioResult>& results, const std::string& romie) {
  std::ostringstream s;
  s << "## Scenario suite: " << (exit_code(results) == 0 ? "PASS" : "FAIL") << "\n\n" << totals_line(results) << " (romie " << romie << ")\n\n";
  s << "| scenario | result | drilled | skipped | collisions | simulated (s) | what failed |\n|---|---|---|---|---|---|---|\n";
  for (const ScenarioResult& r : results) {
    std::string failed;
    for (const std::string& p : problems(r)) {
      std::string line = p.substr(0, 300);
      for (char& c : line)
        if (c == '|' || c == '\n') c = ' ';  // a cell stays a cell
      failed += (failed.empty() ? "" : "; ") + line;
    }
    s << "| " << r.name << " | " << (r.status == CheckStatus::Passed ? "PASS" : r.status == CheckStatus::Failed ? "**FAIL**" : "**ERROR**") << " | ";
    if (r.is_error()) s << "- | - | - | - | ";
    else s << r.drill_stops << "/" << r.sites_total << " | " << r.sites_skipped << " | " << r.collisions << " | " << seconds(r.sim_time_s) << " | ";
    s << failed << " |\n";
  }
  return s.str();
}

}  // namespace romie::sim
