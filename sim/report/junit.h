// JUnit XML of `romie check` results, in the shape CI systems read (GitLab, Jenkins, GitHub
// test reporters): one testsuite per scenario, one testcase per expectation (name = metric,
// failure message = bound and value), an `error` testcase for a scenario that could not run, the
// run directory among the suite's properties. No timestamps, so two runs of the same results
// give the same file, and shards merged give the unsharded file.
#pragma once

#include <string>
#include <vector>

#include "sim/report/check_result.h"

namespace romie::sim {

std::string junit_xml(const std::vector<ScenarioResult>& results, const std::string& romie_version);

}  // namespace romie::sim
