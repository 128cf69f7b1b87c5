#include "tools/model_fidelity.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "common/number_text.h"

namespace romie::tools {

namespace {

using nlohmann::json;

double change_pct(double reference, double candidate) {
  if (reference == 0) return candidate == 0 ? 0.0 : INFINITY;
  return 100.0 * (candidate - reference) / reference;
}

// site -> "drilled" or "skipped: <reason>" or "not_reached", from metrics.json's sites
std::map<int, std::string> outcomes(const json& m) {
  std::map<int, std::string> out;
  for (const json& s : m.value("sites", json::array())) {
    if (!s.is_object()) continue;
    std::string what = s.value("status", "");
    if (s.contains("reason")) what += ": " + s["reason"].get<std::string>();
    out[s.value("site", -1)] = what;
  }
  return out;
}

}  // namespace

FidelityComparison compare_runs(const std::string& name, const json& reference, const json& candidate, double tolerance_pct) {
  FidelityComparison c;
  c.name = name;
  c.reference_time_s = reference.value("sim_time_s", 0.0);
  c.candidate_time_s = candidate.value("sim_time_s", 0.0);
  c.reference_distance_m = reference.value("distance_driven_m", 0.0);
  c.candidate_distance_m = candidate.value("distance_driven_m", 0.0);
  c.time_change_pct = change_pct(c.reference_time_s, c.candidate_time_s);
  c.distance_change_pct = change_pct(c.reference_distance_m, c.candidate_distance_m);
  for (const char* key : {"completed", "drill_stops", "sites_skipped", "sites_not_reached", "collisions"})
    if (reference.value(key, json()) != candidate.value(key, json()))
      c.differences.push_back(std::string(key) + " " + reference.value(key, json()).dump() + " -> " + candidate.value(key, json()).dump());
  const std::map<int, std::string> a = outcomes(reference), b = outcomes(candidate);
  for (const auto& [site, what] : a) {
    const auto it = b.find(site);
    const std::string other = it == b.end() ? "missing" : it->second;
    if (other != what) c.differences.push_back("site " + std::to_string(site) + " " + what + " -> " + other);
  }
  if (!(std::abs(c.time_change_pct) <= tolerance_pct))
    c.differences.push_back("time " + fixed(c.time_change_pct, 2) + " % (tolerance " + fixed(tolerance_pct, 1) + " %)");
  if (!(std::abs(c.distance_change_pct) <= tolerance_pct))
    c.differences.push_back("distance " + fixed(c.distance_change_pct, 2) + " % (tolerance " + fixed(tolerance_pct, 1) + " %)");
  return c;
}

std::string fidelity_line(const FidelityComparison& c) {
  char head[160];
  std::snprintf(head, sizeof head, "%-6s %-22s time %.1f -> %.1f s (%+.2f %%), driven %.1f -> %.1f m (%+.2f %%)", c.agrees() ? "AGREE" : "DIFFER",
                c.name.c_str(), c.reference_time_s, c.candidate_time_s, c.time_change_pct, c.reference_distance_m, c.candidate_distance_m,
                c.distance_change_pct);
  std::string line = head;
  for (const std::string& d : c.differences) line += "\n       " + d;
  return line;
}

json to_json(const FidelityComparison& c, double tolerance_pct) {
  return {{"scenario", c.name},
          {"agrees", c.agrees()},
          {"tolerance_pct", tolerance_pct},
          {"time_s", {{"multibody", c.reference_time_s}, {"raycast", c.candidate_time_s}, {"change_pct", std::round(c.time_change_pct * 100) / 100}}},
          {"distance_m", {{"multibody", c.reference_distance_m}, {"raycast", c.candidate_distance_m}, {"change_pct", std::round(c.distance_change_pct * 100) / 100}}},
          {"differences", c.differences}};
}

}  // namespace romie::tools
