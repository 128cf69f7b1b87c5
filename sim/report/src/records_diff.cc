#include "sim/report/records_diff.h"

#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::sim {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// the records; report.html and summary.md are documents made from them that also show wall time
std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = fs::relative(it->path(), dir).string();
    if (it->is_regular_file() && name != "report.html" && name != "summary.md") out.insert(name);
  }
  return out;
}

// what a line of the file is, as a person looks for it: the event and its time, the sample's time
std::string where_in(const std::string& file, std::size_t line_no, const std::string& line) {
  std::string at = file + " line " + std::to_string(line_no);
  if (file == "events.jsonl") {
    const nlohmann::json e = nlohmann::json::parse(line, nullptr, false);
    if (e.is_object() && e.contains("type") && e.contains("t")) at += " (" + e["type"].dump() + " at t " + e["t"].dump() + " s)";
  } else if (file == "trajectory.csv" && line_no > 1) {
    at += " (sample at t " + line.substr(0, line.find(',')) + " s)";
  }
  return at;
}

// metrics.json without what the wall clock decides
nlohmann::json simulated_metrics(const std::string& text) {
  nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
  if (m.is_object())
    for (const char* k : {"wall_time_s", "real_time_factor", "wall_time_breakdown_s"}) m.erase(k);
  return m;
}

}  // namespace

std::optional<std::string> first_difference(const std::string& dir_a, const std::string& dir_b) {
  const std::set<std::string> a = files_in(dir_a), b = files_in(dir_b);
  for (const std::string& f : a)
    if (!b.count(f)) return f + " is only in the first run";
  for (const std::string& f : b)
    if (!a.count(f)) return f + " is only in the second run";
  for (const std::string& f : a) {
    const std::string ta = read_text_file(dir_a + "/" + f), tb = read_text_file(dir_b + "/" + f);
    if (f == "metrics.json") {
      const nlohmann::json patch = nlohmann::json::diff(simulated_metrics(ta), simulated_metrics(tb));
      if (!patch.empty()) return "metrics.json " + patch[0].value("path", std::string("/")) + " differs";
      continue;
    }
    if (ta == tb) continue;
    const std::vector<std::string> la = lines_of(ta), lb = lines_of(tb);
    for (std::size_t k = 0; k < std::max(la.size(), lb.size()); ++k) {
      const std::string x = k < la.size() ? la[k] : "(end of file)", y = k < lb.size() ? lb[k] : "(end of file)";
      if (x != y) return where_in(f, k + 1, k < la.size() ? x : y) + ": " + excerpt(x, 160) + " vs " + excerpt(y, 160);
    }
    return f + " differs";  // same lines, different line ends
  }
  return std::nullopt;
}

}  // namespace romie::sim
