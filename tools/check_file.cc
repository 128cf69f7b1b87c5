#include "tools/check_file.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::tools {

void write_check_file(const std::string& dir, const CheckFile& f) {
  nlohmann::json list = nlohmann::json::array(), results = nlohmann::json::array();
  for (const ListedScenario& s : f.list) {
    nlohmann::json e = {{"index", s.index}, {"name", s.name}, {"path", s.path}};
    if (!s.sets.empty()) e["set"] = s.sets;
    list.push_back(e);
  }
  for (const sim::ScenarioResult& r : f.results) results.push_back(sim::to_json(r));
  nlohmann::json j = {{"romie", f.romie}, {"shard", f.shard}, {"list", list}, {"results", results}};
  if (!f.sweep.empty()) j["sweep"] = {{"file", f.sweep}, {"name", f.sweep_name}, {"axes", f.axes}};
  write_file_atomically(dir + "/check.json", j.dump(2) + "\n", "--out");
}

CheckFile read_check_file(const std::string& path) {
  const std::string file = std::filesystem::is_directory(path) ? path + "/check.json" : path;
  const nlohmann::json j = nlohmann::json::parse(read_text_file(file), nullptr, false);
  if (!j.is_object()) throw InputError(file, 0, "not JSON (a romie check --out folder holds check.json)");
  CheckFile f;
  try {
    f.romie = j.at("romie").get<std::string>();
    f.shard = j.at("shard").get<std::string>();
    for (const nlohmann::json& s : j.at("list")) {
      ListedScenario l;
      l.index = s.at("index").get<std::size_t>();
      l.name = s.at("name").get<std::string>();
      l.path = s.at("path").get<std::string>();
      if (s.contains("set")) l.sets = s["set"].get<std::vector<std::string>>();
      f.list.push_back(l);
    }
    if (j.contains("sweep")) {
      f.sweep = j["sweep"].at("file").get<std::string>();
      f.sweep_name = j["sweep"].at("name").get<std::string>();
      f.axes = j["sweep"].at("axes").get<std::vector<std::string>>();
      for (const ListedScenario& l : f.list)
        if (l.sets.size() != f.axes.size()) throw InputError(file, 0, "variant '" + l.name + "' does not set every axis");
    }
    for (const nlohmann::json& r : j.at("results")) f.results.push_back(sim::result_from_json(r, file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, std::string("not a romie check result: ") + e.what());
  }
  for (const sim::ScenarioResult& r : f.results)
    if (r.index >= f.list.size() || f.list[r.index].name != r.name) throw InputError(file, 0, "result '" + r.name + "' is not in its list");
  return f;
}

}  // namespace romie::tools
