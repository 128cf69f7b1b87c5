// check.json: what one `romie check` (or one shard of it) leaves in its --out folder, and what
// `romie merge` reads back: the romie version, the whole scenario list (so a merge can name what
// no shard ran), the shard, and a result per scenario it ran.
#pragma once

#include <string>
#include <vector>

#include "sim/report/check_result.h"
#include "tools/scenario_list.h"

namespace romie::tools {

struct CheckFile {
  std::string romie;                  // version of the romie that ran them
  std::string shard = "1/1";
  std::vector<ListedScenario> list;   // the whole list (index, name, path)
  std::vector<sim::ScenarioResult> results;  // in list order
  std::string sweep;                  // the sweep file the list came from ("" for a scenario list)
  std::string sweep_name;             // and its name (`name:`, or the file's stem)
  std::vector<std::string> axes;      // its axes' keys, in order (each listed variant sets them)
};

// written atomically to DIR/check.json
void write_check_file(const std::string& dir, const CheckFile& f);
// `path` is a check --out folder or its check.json; throws InputError naming it
CheckFile read_check_file(const std::string& path);

}  // namespace romie::tools
