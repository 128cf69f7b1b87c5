// *.sweep.yaml -> Sweep (format in scenarios/README.md)
#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "common/file_digest.h"
#include "common/input_error.h"
#include "common/yaml_reader.h"
#include "sim/mission/sweep.h"

namespace romie::sim {

namespace {

constexpr std::size_t kMaxVariants = 100000;  // 100 000 missions of two seconds: 55 CPU hours

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// a variant's id: its values alone (key=value lines in axis order), hashed
std::string variant_id(const std::vector<SweepAxis>& axes, const std::vector<std::string>& values) {
  std::string canonical;
  for (std::size_t a = 0; a < axes.size(); ++a) canonical += axes[a].key + "=" + values[a] + "\n";
  return "v" + sha256_of(canonical).substr(0, 10);
}

}  // namespace

Sweep load_sweep(const std::string& path) {
  const yaml::Document doc = yaml::load(path);
  if (!doc.root.IsMap()) yaml::fail(doc, doc.root, "", "expected a map: scenario, axes (and name, exclude, sample)");
  yaml::reject_unknown_keys(doc, doc.root, {"name", "scenario", "axes", "exclude", "sample"}, "");
  Sweep w;
  w.path = path;
  std::string stem = std::filesystem::path(path).filename().string();
  for (const char* ext : {".sweep.yaml", ".yaml"})
    if (stem.size() > std::string(ext).size() && stem.rfind(ext) == stem.size() - std::string(ext).size()) {
      stem.resize(stem.size() - std::string(ext).size());
      break;
    }
  w.name = yaml::text(doc, doc.root, "name", stem);
  if (!is_run_name(w.name))  // its results go to out/<name> by default
    yaml::fail(doc, doc.root["name"].IsDefined() ? doc.root["name"] : doc.root, "name", "'" + excerpt(w.name) + "' is not a run name: " + kRunNameRule);
  const std::string given = yaml::text(doc, doc.root, "scenario", "", true);
  w.scenario = yaml::resolve_path(doc, given);
  // the base must load as it is: its own mistakes are its file's
  load_scenario(w.scenario);

  const YAML::Node axes = yaml::child(doc, doc.root, "axes", true);
  if (!axes.IsMap() || axes.size() == 0) yaml::fail(doc, axes, "axes", "expected a map of scenario keys to lists of values");
  std::size_t product = 1;
  for (const auto& kv : axes) {
    SweepAxis a;
    a.key = kv.first.Scalar();
    a.line = yaml::line_of(kv.first);
    const std::string where = "axes." + a.key;
    if (!kv.second.IsSequence() || kv.second.size() == 0) yaml::fail(doc, kv.second, where, "expected a non-empty list of values");
    for (const YAML::Node& v : kv.second) {
      a.values.push_back(flow_text(v));
      if (std::count(a.values.begin(), a.values.end(), a.values.back()) > 1) yaml::fail(doc, v, where, "the value " + a.values.back() + " is listed twice");
      // each value must load with the base (a typo in a key or a value out of range shows here,
      // not in the hundredth array task)
      try {
        load_scenario(w.scenario, {{a.key, a.values.back(), path + ":" + std::to_string(yaml::line_of(v))}});
      } catch (const InputError& e) {
        yaml::fail(doc, v, where, "the value " + a.values.back() + " does not load with " + given + ": " + e.message());
      }
    }
    product *= a.values.size();
    if (product > kMaxVariants) yaml::fail(doc, kv.second, where, "the axes make over " + std::to_string(kMaxVariants) + " variants");
    w.axes.push_back(a);
  }
  w.product = product;

  // exclusions: a variant whose values match every key of an entry is left out
  struct Rule {
    std::vector<std::pair<std::size_t, std::string>> match;  // axis, value
  };
  std::vector<Rule> rules;
  const YAML::Node exclude = yaml::child(doc, doc.root, "exclude", false);
  if (exclude.IsDefined()) {
    if (!exclude.IsSequence()) yaml::fail(doc, exclude, "exclude", "expected a list of {axis: value, ...}");
    for (const YAML::Node& e : exclude) {
      if (!e.IsMap() || e.size() == 0) yaml::fail(doc, e, "exclude", "expected {axis: value, ...}");
      Rule r;
      for (const auto& kv : e) {
        const std::string key = kv.first.Scalar();
        const auto axis = std::find_if(w.axes.begin(), w.axes.end(), [&](const SweepAxis& a) { return a.key == key; });
        if (axis == w.axes.end()) yaml::fail(doc, kv.first, "exclude." + key, "is not one of the axes");
        const std::string value = flow_text(kv.second);
        if (std::find(axis->values.begin(), axis->values.end(), value) == axis->values.end())
          yaml::fail(doc, kv.second, "exclude." + key, value + " is not one of its values");
        r.match.emplace_back(static_cast<std::size_t>(axis - w.axes.begin()), value);
      }
      rules.push_back(r);
    }
  }

  for (std::size_t i = 0; i < product; ++i) {
    SweepVariant v;
    v.index = i;
    std::size_t rest = i;
    v.values.resize(w.axes.size());
    for (std::size_t a = w.axes.size(); a-- > 0;) {
      v.values[a] = w.axes[a].values[rest % w.axes[a].values.size()];
      rest /= w.axes[a].values.size();
    }
    const bool excluded = std::any_of(rules.begin(), rules.end(), [&](const Rule& r) {
      return std::all_of(r.match.begin(), r.match.end(), [&](const auto& m) { return v.values[m.first] == m.second; });
    });
    if (excluded) continue;
    v.id = variant_id(w.axes, v.values);
    for (std::size_t a = 0; a < w.axes.size(); ++a) v.overrides.push_back({w.axes[a].key, v.values[a], path + ":" + std::to_string(w.axes[a].line)});
    w.variants.push_back(v);
  }
  if (w.variants.empty()) yaml::fail(doc, exclude, "exclude", "leaves no variant");

  // a seeded sample, kept in the product's order
  const YAML::Node sample = yaml::child(doc, doc.root, "sample", false);
  if (sample.IsDefined()) {
    yaml::reject_unknown_keys(doc, sample, {"count", "seed"}, "sample");
    const auto count = static_cast<std::size_t>(yaml::integer(doc, sample, "sample.count", 0, 1, static_cast<long>(kMaxVariants), true));
    const auto seed = static_cast<std::uint64_t>(yaml::integer(doc, sample, "sample.seed", 1, 0, 1L << 53));
    if (count < w.variants.size()) {
      std::vector<std::size_t> pick(w.variants.size());
      std::iota(pick.begin(), pick.end(), 0);
      std::mt19937_64 rng(seed);
      for (std::size_t k = 0; k < count; ++k) {  // a partial Fisher-Yates shuffle: the first `count` are the sample
        std::uniform_int_distribution<std::size_t> d(k, pick.size() - 1);
        std::swap(pick[k], pick[d(rng)]);
      }
      pick.resize(count);
      std::sort(pick.begin(), pick.end());
      std::vector<SweepVariant> kept;
      for (std::size_t k : pick) kept.push_back(w.variants[k]);
      w.variants = kept;
    }
  }
  return w;
}

}  // namespace romie::sim
