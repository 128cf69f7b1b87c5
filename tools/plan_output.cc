#include "tools/plan_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/atomic_file.h"
#include "common/csv_cell.h"
#include "common/input_error.h"
#include "common/rounding.h"

namespace romie::tools {
namespace {

std::string extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// the checks of --out that need no answer: a type write_plan knows, and GeoJSON only for lat,lon
void check_plan_type(const std::string& path, bool geographic) {
  const std::string ext = extension(path);
  if (ext != ".json" && ext != ".csv" && ext != ".geojson")
    throw InputError("--out", 0, "unknown output type '" + path + "' (use .json, .csv or .geojson)");
  if (ext == ".geojson" && !geographic)
    throw InputError("--out", 0, "GeoJSON needs lat,lon sites; write .json or .csv for x,y sites");
}

}  // namespace

nlohmann::json plan_to_json(const planner::PlanResult& r, const planner::SiteSet& sites, std::uint64_t seed) {
  nlohmann::json j;
  j["solver"] = r.solver;
  j["objective"] = planner::to_string(r.objective);
  j["metric"] = planner::to_string(r.metric);
  j["units"] = r.units;
  j["n"] = r.n;
  j["start"] = r.start;
  if (r.end >= 0) j["end"] = r.end;
  j["order"] = r.order;
  // the sites' own ids and names, in the order's order, when the file gave them
  if (sites.has_ids()) {
    nlohmann::json ids = nlohmann::json::array();
    for (int k : r.order) ids.push_back(sites.id[k]);
    j["order_ids"] = ids;
  }
  if (sites.has_names()) {
    nlohmann::json names = nlohmann::json::array();
    for (int k : r.order) names.push_back(sites.name[k]);
    j["order_names"] = names;
  }
  j["length_m"] = to_mm(r.length);
  if (r.lower_bound) {
    j["lower_bound_m"] = to_mm(*r.lower_bound);
    j["gap_to_bound_pct"] = rounded(100.0 * (r.length - *r.lower_bound) / std::max(*r.lower_bound, 1e-12), 1e4);
    j["bound_method"] = r.bound_method;
  } else {
    j["lower_bound_m"] = nullptr;
  }
  j["proven_optimal"] = r.proven_optimal;
  j["time_s"] = rounded(r.time_s, 1e6);
  j["bound_time_s"] = rounded(r.bound_time_s, 1e6);
  if (std::isfinite(r.time_limit_s)) j["time_limit_s"] = r.time_limit_s;
  else j["time_limit_s"] = nullptr;
  j["hit_time_limit"] = r.hit_time_limit();
  j["status"] = to_string(r.status);
  j["threads"] = r.threads;
  j["seed"] = seed;
  j["iterations"] = r.iterations;
  if (r.learning) {
    const planner::QLearningParams& l = *r.learning;
    j["learning"] = {{"setting", planner::describe(l)}, {"alpha", l.alpha},         {"gamma", l.gamma},
                     {"epsilon", l.epsilon},          {"epsilon_decay", l.epsilon_decay}, {"epsilon_min", l.epsilon_min},
                     {"episodes", l.episodes}};
  }
  j["sites_file"] = sites.source;
  nlohmann::json dups = nlohmann::json::array();
  for (const auto& [a, b] : r.duplicates) dups.push_back({a, b});
  j["duplicates"] = dups;
  return j;
}

void check_output_folder(const std::string& path, const std::string& option) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!folder.empty() && !std::filesystem::is_directory(folder, error))
    throw InputError(option, 0, "cannot write " + path + ": no folder " + folder.string());
}

void check_plan_output(const std::string& path, bool geographic) {
  check_plan_type(path, geographic);
  check_output_folder(path, "--out");
}

void write_plan(const std::string& path, const planner::PlanResult& r, const planner::SiteSet& sites,
                const nlohmann::json& answer) {
  const bool geo = sites.geographic();
  check_plan_type(path, geo);
  const std::string ext = extension(path);
  std::ostringstream text;
  text << std::setprecision(10);
  if (ext == ".json") {
    text << answer.dump(2) << "\n";
  } else if (ext == ".csv") {
    text << "seq,site," << (sites.has_ids() ? "id," : "") << (geo ? "lat,lon" : "x,y") << "\n";
    std::vector<int> seq = r.order;
    if (r.objective == planner::Objective::Closed) seq.push_back(r.order.front());
    for (size_t k = 0; k < seq.size(); ++k) {
      text << k << "," << seq[k] << ",";
      if (sites.has_ids()) text << csv_cell(sites.id[seq[k]]) << ",";
      text << sites.a[seq[k]] << "," << sites.b[seq[k]] << "\n";
    }
  } else {  // .geojson
    nlohmann::json coords = nlohmann::json::array();
    std::vector<int> seq = r.order;
    if (r.objective == planner::Objective::Closed) seq.push_back(r.order.front());
    for (int s : seq) coords.push_back({sites.b[s], sites.a[s]});
    nlohmann::json props = answer;
    props.erase("order");
    nlohmann::json fc = {{"type", "FeatureCollection"},
                         {"features", {{{"type", "Feature"},
                                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                                        {"properties", props}}}}};
    text << fc.dump(2) << "\n";
  }
  write_file_atomically(path, text.str(), "--out");
}

}  // namespace romie::tools
