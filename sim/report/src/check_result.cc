#include "sim/report/check_result.h"

#include <algorithm>
#include <cstdio>

#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::sim {

const char* to_string(CheckStatus s) {
  switch (s) {
    case CheckStatus::Passed: return "passed";
    case CheckStatus::Failed: return "failed";
    case CheckStatus::BadInput: return "bad_input";
    case CheckStatus::Crashed: return "crashed";
    case CheckStatus::NotRun: return "not_run";
  }
  return "?";
}

namespace {

CheckStatus status_named(const std::string& s, const std::string& where) {
  for (CheckStatus c : {CheckStatus::Passed, CheckStatus::Failed, CheckStatus::BadInput, CheckStatus::Crashed, CheckStatus::NotRun})
    if (s == to_string(c)) return c;
  throw InputError(where, 0, "unknown status '" + excerpt(s) + "'");
}

}  // namespace

void read_run_directory(const std::string& dir, ScenarioResult* r) {
  const std::string path = dir + "/metrics.json";
  const nlohmann::json m = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (!m.is_object() || !m.contains("expectations") || !m["expectations"].is_array() || !m.contains("completed"))
    throw InputError(path, 0, "not the metrics.json of a run");
  try {
    r->verdicts.clear();
    for (const nlohmann::json& v : m["expectations"]) r->verdicts.push_back(verdict_from_json(v));
    r->completed = m.at("completed").get<bool>();
    if (r->verdicts.empty()) {  // no expectations: the run passes by completing
      Verdict v;
      v.name = "completed";
      v.expected = "== true";
      v.actual = r->completed ? "true" : "false";
      v.passed = r->completed;
      r->verdicts.push_back(v);
    }
    r->seed = m.at("seed").get<std::uint64_t>();
    r->drill_stops = m.at("drill_stops").get<int>();
    r->collisions = m.at("collisions").get<int>();
    r->sites_total = m.at("sites_total").get<std::size_t>();
    r->sites_skipped = m.at("sites_skipped").get<std::size_t>();
    r->sim_time_s = m.at("sim_time_s").get<double>();
    r->wall_time_s = m.at("wall_time_s").get<double>();
    r->distance_driven_m = m.at("distance_driven_m").get<double>();
    const nlohmann::json& ttc = m.at("time_to_complete_s");
    r->time_to_complete_s = ttc.is_number() ? ttc.get<double>() : std::nan("");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not the metrics.json of a run: ") + e.what());
  }
  r->status = std::all_of(r->verdicts.begin(), r->verdicts.end(), [](const Verdict& v) { return v.ok(); }) ? CheckStatus::Passed
                                                                                                              : CheckStatus::Failed;
  // stopped by SIGINT or SIGTERM (a CI job's timeout): it did not run to its end, so its
  // expectations say nothing
  if (m.contains("end_reason") && m["end_reason"] == "interrupted") {
    r->status = CheckStatus::NotRun;
    r->error = "interrupted (SIGINT or SIGTERM) at simulated t " + m["sim_time_s"].dump() + " s";
  }
}

nlohmann::json to_json(const ScenarioResult& r) {
  nlohmann::json verdicts = nlohmann::json::array();
  for (const Verdict& v : r.verdicts) verdicts.push_back(to_json(v));
  return {{"index", r.index},
          {"name", r.name},
          {"path", r.path},
          {"run_directory", r.run_directory},
          {"status", to_string(r.status)},
          {"error", r.error},
          {"verdicts", verdicts},
          {"seed", r.seed},
          {"completed", r.completed},
          {"drill_stops", r.drill_stops},
          {"sites_total", r.sites_total},
          {"sites_skipped", r.sites_skipped},
          {"collisions", r.collisions},
          {"sim_time_s", r.sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"distance_driven_m", r.distance_driven_m},
          {"time_to_complete_s", std::isfinite(r.time_to_complete_s) ? nlohmann::json(r.time_to_complete_s) : nlohmann::json(nullptr)}};
}

ScenarioResult result_from_json(const nlohmann::json& j, const std::string& where) {
  ScenarioResult r;
  try {
    r.index = j.at("index").get<std::size_t>();
    r.name = j.at("name").get<std::string>();
    r.path = j.at("path").get<std::string>();
    r.run_directory = j.at("run_directory").get<std::string>();
    r.status = status_named(j.at("status").get<std::string>(), where);
    r.error = j.at("error").get<std::string>();
    for (const nlohmann::json& v : j.at("verdicts")) r.verdicts.push_back(verdict_from_json(v));
    r.seed = j.at("seed").get<std::uint64_t>();
    r.completed = j.at("completed").get<bool>();
    r.drill_stops = j.at("drill_stops").get<int>();
    r.sites_total = j.at("sites_total").get<std::size_t>();
    r.sites_skipped = j.at("sites_skipped").get<std::size_t>();
    r.collisions = j.at("collisions").get<int>();
    r.sim_time_s = j.at("sim_time_s").get<double>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.distance_driven_m = j.value("distance_driven_m", 0.0);
    const nlohmann::json ttc = j.value("time_to_complete_s", nlohmann::json());
    r.time_to_complete_s = ttc.is_number() ? ttc.get<double>() : std::nan("");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, 0, std::string("not a romie check result: ") + e.what());
  }
  return r;
}

std::string summary_line(const ScenarioResult& r) {
  char line[512];
  if (r.is_error()) {
    std::snprintf(line, sizeof line, "ERROR %-22s %s: %s", r.name.c_str(), to_string(r.status), r.error.c_str());
    return line;
  }
  std::snprintf(line, sizeof line, "%s %-22s %d/%zu drilled, %zu skipped, %d collisions, sim %.1f s, wall %.1f s",
                r.status == CheckStatus::Passed ? "PASS " : "FAIL ", r.name.c_str(), r.drill_stops, r.sites_total, r.sites_skipped,
                r.collisions, r.sim_time_s, r.wall_time_s);
  std::string out = line;
  for (const Verdict& v : r.verdicts)
    if (!v.ok()) out += "\n      " + verdict_line(v);
  return out;
}

std::string totals_line(const std::vector<ScenarioResult>& results) {
  std::size_t passed = 0, failed = 0, errors = 0;
  for (const ScenarioResult& r : results) {
    if (r.is_error()) ++errors;
    else if (r.status == CheckStatus::Passed) ++passed;
    else ++failed;
  }
  std::string line = std::to_string(passed) + " passed, " + std::to_string(failed) + " failed";
  if (errors > 0) line += ", " + std::to_string(errors) + (errors == 1 ? " error" : " errors");
  return line;
}

int exit_code(const std::vector<ScenarioResult>& results) {
  int code = 0;
  for (const ScenarioResult& r : results) {
    const int c = r.status == CheckStatus::Passed ? 0 : r.status == CheckStatus::Failed ? 1 : r.status == CheckStatus::BadInput ? 2 : 3;
    code = std::max(code, c);
  }
  return code;
}

}  // namespace romie::sim
