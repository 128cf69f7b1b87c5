// What `romie sweep --run` and `romie merge` of a sweep's shards write beside check.json:
// sweep.csv, sweep-stats.csv, report.html (the sweep report) and summary.md.
#pragma once

#include <string>

#include "tools/check_file.h"

namespace romie::tools {

// `gl` names the backend for the best and worst variants' frames ("" or one that cannot start:
// the report says it has none)
void write_sweep_outputs(const std::string& out, const CheckFile& file, const std::string& gl);

}  // namespace romie::tools
