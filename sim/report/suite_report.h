// The report of a scenario suite (`romie check`, `romie merge`): report.html and summary.md in
// the results folder, beside check.json. A row per scenario in list order: its result, headline
// figures, what failed (the bound and the value, or the error), a link to its run's own report;
// then the end of each run that has frames (`romie check --render`), its overview embedded. The
// summary is the same table in Markdown, a few KiB, for a CI job page.
#pragma once

#include <string>
#include <vector>

#include "sim/report/check_result.h"

namespace romie::sim {

// `report_dir` is where report.html goes (links to the runs' reports are relative to it)
std::string suite_report_html(const std::vector<ScenarioResult>& results, const std::string& romie, const std::string& report_dir);
std::string suite_summary_markdown(const std::vector<ScenarioResult>& results, const std::string& romie);

}  // namespace romie::sim
