#include "tools/scenario_list.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "common/input_error.h"
#include "sim/mission/scenario.h"

namespace romie::tools {

namespace fs = std::filesystem;

namespace {

// a folder's scenario files: *.yaml by name (sweep files, *.sweep.yaml, are not scenarios)
std::vector<std::string> scenarios_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool yaml = name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0;
    const bool sweep = name.size() > 11 && name.compare(name.size() - 11, 11, ".sweep.yaml") == 0;
    if (e.is_regular_file() && yaml && !sweep && name[0] != '.') out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<ListedScenario> scenario_list(const std::vector<std::string>& args) {
  std::vector<std::string> paths;
  for (const std::string& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      const std::vector<std::string> found = scenarios_in(a);
      if (found.empty()) throw InputError(a, 0, "holds no scenario file (*.yaml)");
      paths.insert(paths.end(), found.begin(), found.end());
    } else if (fs::exists(a, ec)) {
      paths.push_back(a);
    } else {
      throw InputError(a, 0, "no such scenario file or folder");
    }
  }
  std::vector<ListedScenario> list;
  std::map<std::string, std::string> by_name;
  for (const std::string& p : paths) {
    if (std::any_of(list.begin(), list.end(), [&](const ListedScenario& s) { return fs::equivalent(s.path, p); })) continue;
    ListedScenario s;
    s.index = list.size();
    s.path = p;
    try {
      s.name = sim::load_scenario(p).name;
    } catch (const InputError& e) {
      s.name = fs::path(p).stem().string();
      s.load_error = e.what();
    }
    const auto [it, fresh] = by_name.emplace(s.name, p);
    if (!fresh) throw InputError(p, 0, "has the name '" + s.name + "' of " + it->second + " too; their run directories would collide (give one a name:)");
    list.push_back(s);
  }
  return list;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const std::size_t slash = text.find('/');
  const auto whole = [](const std::string& t) { return !t.empty() && t.size() < 7 && std::all_of(t.begin(), t.end(), ::isdigit); };
  if (slash == std::string::npos || !whole(text.substr(0, slash)) || !whole(text.substr(slash + 1)))
    throw InputError("--shard", 0, "expected I/N (such as 2/4), not '" + excerpt(text) + "'");
  s.i = std::stoul(text.substr(0, slash));
  s.n = std::stoul(text.substr(slash + 1));
  if (s.n < 1 || s.i < 1 || s.i > s.n) throw InputError("--shard", 0, "expected 1 <= I <= N, not " + text);
  return s;
}

std::vector<ListedScenario> in_shard(const std::vector<ListedScenario>& list, const Shard& shard) {
  std::vector<ListedScenario> out;
  for (const ListedScenario& s : list)
    if (s.index % shard.n == shard.i - 1) out.push_back(s);
  return out;
}

}  // namespace romie::tools
