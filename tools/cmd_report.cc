// romie report RUNDIR... --out FILE.html: one run's report (report.html's, again from its
// records) or, for several run directories, one comparison report: a row per run with the
// differences marked and their overview frames side by side. Self-contained HTML, written whole.
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "sim/report/html_report.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct ReportArgs {
  std::vector<std::string> run_dirs;
  std::string out;
};

int run_report(const ReportArgs& a) {
  // everything is read and built before the file is written: a damaged run leaves no half report
  const std::string html = a.run_dirs.size() == 1 ? sim::run_report_html(a.run_dirs[0]) : sim::comparison_report_html(a.run_dirs);
  write_file_atomically(a.out, html, "--out");
  std::cerr << "romie report: " << a.out << " (" << html.size() / 1024 << " KiB, " << a.run_dirs.size() << (a.run_dirs.size() == 1 ? " run" : " runs") << ")\n";
  return 0;
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* r = app.add_subcommand("report", "a self-contained HTML report of one run, or a comparison of several");
  r->add_option("RUNDIR", a->run_dirs, "run directories (romie run's --out)")->required();
  r->add_option("--out", a->out, "the HTML file to write")->required();
  return {r, [a] { return run_report(*a); }};
}

}  // namespace romie::tools
