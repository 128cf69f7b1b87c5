#include "sim/report/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "common/base64.h"
#include "common/csv_cell.h"
#include "common/number_text.h"
#include "common/input_error.h"
#include "sim/render/png_file.h"
#include "sim/render/top_down.h"
#include "sim/report/html_report.h"
#include "sim/report/scene_file.h"
#include "sim/report/svg_plot.h"

namespace romie::sim {

namespace {

using svg::escape;

constexpr std::size_t kMaxRowsPerAxis = 12;  // an axis with more values is left to sweep-stats.csv in the report

struct Figure {
  const char* name;
  int digits;  // in sweep.csv
  std::function<double(const ScenarioResult&)> of;  // NaN: this run has none
};

const std::vector<Figure>& figures() {
  static const std::vector<Figure> f = {
      {"time_to_complete_s", 3, [](const ScenarioResult& r) { return r.time_to_complete_s; }},
      {"drill_stops", 0, [](const ScenarioResult& r) { return static_cast<double>(r.drill_stops); }},
      {"sites_skipped", 0, [](const ScenarioResult& r) { return static_cast<double>(r.sites_skipped); }},
      {"collisions", 0, [](const ScenarioResult& r) { return static_cast<double>(r.collisions); }},
      {"distance_driven_m", 3, [](const ScenarioResult& r) { return r.distance_driven_m; }},
  };
  return f;
}

std::string number(double v, int digits = 3) {
  return std::isfinite(v) ? fixed(v, digits) : "";
}

bool ran(const ScenarioResult& r) { return !r.is_error(); }

struct Stats {
  std::size_t n = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
};

Stats stats_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;  // the sample's
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

// each axis' values in the order they first appear (the sweep file's order)
std::vector<std::vector<std::string>> values_by_axis(const std::vector<std::string>& axes, const std::vector<SweepRow>& rows) {
  std::vector<std::vector<std::string>> out(axes.size());
  for (const SweepRow& r : rows)
    for (std::size_t a = 0; a < axes.size() && a < r.values.size(); ++a)
      if (std::find(out[a].begin(), out[a].end(), r.values[a]) == out[a].end()) out[a].push_back(r.values[a]);
  return out;
}

std::vector<double> column(const std::vector<SweepRow>& rows, std::size_t axis, const std::string& value, const Figure& f) {
  std::vector<double> v;
  for (const SweepRow& r : rows)
    if (ran(r.result) && axis < r.values.size() && r.values[axis] == value) v.push_back(f.of(r.result));
  return v;
}

// the overview at the end, drawn from the run's records
std::string end_overview(GlContext& gl, const std::string& dir) {
  const Scene scene = read_scene(dir);
  const Image img = render_top_down(gl, scene, scene.end_t, overview_view(scene, 960, 540));
  return "data:image/png;base64," + base64_of(png_bytes(img));
}

}  // namespace

std::string sweep_csv(const std::vector<std::string>& axes, const std::vector<SweepRow>& rows) {
  std::ostringstream o;
  o << "id";
  for (const std::string& a : axes) o << "," << csv_cell(a);
  o << ",status,completed,sim_time_s";
  for (const Figure& f : figures()) o << "," << f.name;
  o << ",sites_total\n";
  for (const SweepRow& r : rows) {
    o << csv_cell(r.result.name);
    for (const std::string& v : r.values) o << "," << csv_cell(v);
    o << "," << to_string(r.result.status);
    if (!ran(r.result)) {
      o << ",,";
      for (std::size_t k = 0; k <= figures().size(); ++k) o << ",";
      o << "\n";
      continue;
    }
    o << "," << (r.result.completed ? "true" : "false") << "," << number(r.result.sim_time_s, 2);
    for (const Figure& f : figures()) o << "," << number(f.of(r.result), f.digits);
    o << "," << r.result.sites_total << "\n";
  }
  return o.str();
}

std::string sweep_stats_csv(const std::vector<std::string>& axes, const std::vector<SweepRow>& rows) {
  std::ostringstream o;
  o << "axis,value,figure,n,mean,sd,min,max\n";
  const auto values = values_by_axis(axes, rows);
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (const std::string& v : values[a])
      for (const Figure& f : figures()) {
        const Stats s = stats_of(column(rows, a, v, f));
        o << csv_cell(axes[a]) << "," << csv_cell(v) << "," << f.name << "," << s.n << "," << number(s.mean) << "," << number(s.sd) << ","
          << number(s.min) << "," << number(s.max) << "\n";
      }
  return o.str();
}

std::string sweep_report_html(const std::string& name, const std::vector<std::string>& axes, const std::vector<SweepRow>& rows,
                              const std::string& romie, GlContext* gl) {
  std::vector<ScenarioResult> results;
  for (const SweepRow& r : rows) results.push_back(r.result);
  const int code = exit_code(results);
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>ROMIE sweep " << escape(name) << "</title>" << report_style()
    << "</head><body>";
  h << "<h1>Sweep " << escape(name) << " <span class=\"badge " << (code == 0 ? "pass\">PASS" : "fail\">FAIL") << "</span></h1>";
  h << "<p>" << rows.size() << " variants over ";
  for (std::size_t a = 0; a < axes.size(); ++a) h << (a ? ", " : "") << "<code>" << escape(axes[a]) << "</code>";
  h << ": " << escape(totals_line(results)) << ", romie " << escape(romie) << ". The table of every variant is sweep.csv beside this file.</p>";
  // per axis and value, the figures over the other axes
  const auto values = values_by_axis(axes, rows);
  h << "<h2>Statistics per axis value</h2><table><tr><th>axis</th><th>value</th><th>variants run</th>";
  for (const Figure& f : figures()) h << "<th>" << escape(f.name) << "<br>mean (sd) [min, max]</th>";
  h << "</tr>";
  std::vector<std::string> long_axes;  // too many values to read as rows: sweep-stats.csv has them
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (values[a].size() > kMaxRowsPerAxis) {
      long_axes.push_back(axes[a] + " (" + std::to_string(values[a].size()) + " values)");
      continue;
    }
    for (const std::string& v : values[a]) {
      h << "<tr><td><code>" << escape(axes[a]) << "</code></td><td>" << escape(v) << "</td><td class=\"num\">" << column(rows, a, v, figures()[1]).size() << "</td>";
      for (const Figure& f : figures()) {
        const Stats s = stats_of(column(rows, a, v, f));
        h << "<td class=\"num\">" << (s.n ? number(s.mean, 1) + " (" + number(s.sd, 1) + ") [" + number(s.min, 1) + ", " + number(s.max, 1) + "]" : "-") << "</td>";
      }
      h << "</tr>";
    }
  }
  h << "</table>";
  if (!long_axes.empty()) {
    h << "<p>Per value of ";
    for (std::size_t k = 0; k < long_axes.size(); ++k) h << (k ? ", " : "") << "<code>" << escape(long_axes[k]) << "</code>";
    h << ": in sweep-stats.csv (too many to read here).</p>";
  }
  // box plots per axis that varies
  h << "<h2>Per axis</h2>";
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (values[a].size() < 2 || values[a].size() > kMaxRowsPerAxis) continue;
    for (std::size_t k : {std::size_t{0}, std::size_t{1}}) {
      std::vector<std::pair<std::string, std::vector<double>>> groups;
      for (const std::string& v : values[a]) {
        std::vector<double> c = column(rows, a, v, figures()[k]);
        c.erase(std::remove_if(c.begin(), c.end(), [](double x) { return !std::isfinite(x); }), c.end());
        groups.emplace_back(v, c);
      }
      h << svg::box_plot(std::string(k == 0 ? "time to complete" : "drill stops") + " per " + axes[a], k == 0 ? "time to complete (s)" : "drill stops", groups)
        << " ";
    }
  }
  // what did not pass
  h << "<h2>Variants that failed or did not run</h2>";
  std::ostringstream bad;
  for (const SweepRow& r : rows)
    if (r.result.status != CheckStatus::Passed) {
      bad << "<tr><td><code>" << escape(r.result.name) << "</code></td><td>";
      for (std::size_t a = 0; a < axes.size() && a < r.values.size(); ++a) bad << escape(axes[a] + "=" + r.values[a]) << " ";
      bad << "</td><td>" << escape(summary_line(r.result)) << "</td></tr>";
    }
  if (bad.str().empty()) h << "<p>None: every variant passed.</p>";
  else h << "<table><tr><th>variant</th><th>values</th><th>result</th></tr>" << bad.str() << "</table>";
  // best and worst by time to complete (a run that did not complete is the worst)
  const SweepRow *best = nullptr, *worst = nullptr;
  const auto key = [](const SweepRow& r) { return std::isfinite(r.result.time_to_complete_s) ? r.result.time_to_complete_s : 1e300; };
  for (const SweepRow& r : rows) {
    if (!ran(r.result)) continue;
    if (!best || key(r) < key(*best)) best = &r;
    if (!worst || key(r) > key(*worst)) worst = &r;
  }
  h << "<h2>Best and worst variant at their end</h2>";
  if (!best) h << "<p>No variant ran.</p>";
  else if (!gl) h << "<p>Drawn without a GL backend here: no frames.</p>";
  for (const auto& [which, r] : {std::pair{"fastest", best}, std::pair{"slowest", worst}}) {
    if (!r || !gl) continue;
    std::string values_text;
    for (std::size_t a = 0; a < axes.size() && a < r->values.size(); ++a) values_text += axes[a] + "=" + r->values[a] + " ";
    const std::string caption = std::string(which) + ": " + r->result.name + " (" + values_text + ") " +
                                (std::isfinite(r->result.time_to_complete_s) ? number(r->result.time_to_complete_s, 1) + " s" : "did not complete");
    try {
      h << "<figure><img alt=\"" << escape(caption) << "\" src=\"" << end_overview(*gl, r->result.run_directory) << "\"><figcaption>" << escape(caption)
        << "</figcaption></figure>";
    } catch (const InputError& e) {
      h << "<p>" << escape(caption) << ": not drawn, its run directory is damaged (" << escape(e.what()) << ").</p>";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace romie::sim
