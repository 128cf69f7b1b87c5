// A sweep's results as tables and a report (`romie sweep --run`, `romie merge` of its shards):
// sweep.csv, a row per variant (its axis values, its result, its simulated figures; wall time
// is left out, so the table of the same sweep is the same however it was run); sweep-stats.csv,
// per axis and value the count, mean, standard deviation, least and greatest of each figure over
// the other axes; report.html with that table, box plots per axis and the best and worst
// variants' overviews at their end (drawn from their records when a GL context is given).
#pragma once

#include <string>
#include <vector>

#include "sim/render/gl_context.h"
#include "sim/report/check_result.h"

namespace romie::sim {

struct SweepRow {
  std::vector<std::string> values;  // one per axis
  ScenarioResult result;
};

std::string sweep_csv(const std::vector<std::string>& axes, const std::vector<SweepRow>& rows);
std::string sweep_stats_csv(const std::vector<std::string>& axes, const std::vector<SweepRow>& rows);
std::string sweep_report_html(const std::string& name, const std::vector<std::string>& axes, const std::vector<SweepRow>& rows,
                              const std::string& romie, GlContext* gl);

}  // namespace romie::sim
