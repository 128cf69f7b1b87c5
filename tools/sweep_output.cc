#include "tools/sweep_output.h"

#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "sim/render/gl_context.h"
#include "sim/report/suite_report.h"
#include "sim/report/sweep_table.h"

namespace romie::tools {

void write_sweep_outputs(const std::string& out, const CheckFile& f, const std::string& gl_name) {
  // a row per listed variant this file has a result for, in list order
  std::vector<sim::SweepRow> rows;
  for (const sim::ScenarioResult& r : f.results) {
    sim::SweepRow row;
    for (const std::string& kv : f.list.at(r.index).sets) row.values.push_back(kv.substr(kv.find('=') + 1));
    row.result = r;
    rows.push_back(row);
  }
  std::unique_ptr<sim::GlContext> gl;
  if (!gl_name.empty()) {
    try {
      gl = sim::make_gl_context(gl_name);
    } catch (const sim::RenderError& e) {
      std::cerr << "romie: the sweep report goes without frames: " << e.what() << "\n";
    }
  }
  write_file_atomically(out + "/sweep.csv", sim::sweep_csv(f.axes, rows), "--out");
  write_file_atomically(out + "/sweep-stats.csv", sim::sweep_stats_csv(f.axes, rows), "--out");
  write_file_atomically(out + "/report.html", sim::sweep_report_html(f.sweep_name, f.axes, rows, f.romie, gl.get()), "--out");
  write_file_atomically(out + "/summary.md", sim::suite_summary_markdown(f.results, f.romie), "--out");
}

}  // namespace romie::tools
