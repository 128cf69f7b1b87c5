#include "common/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/text_file.h"

namespace romie::yaml {

namespace {

// yaml-cpp keeps the first of two equal keys and says nothing; a second value someone wrote
// must not be silently ignored. Walks the tree with an explicit stack (no recursion on depth)
void reject_repeated_keys(const std::string& path, const YAML::Node& root) {
  std::vector<YAML::Node> stack = {root};
  while (!stack.empty()) {
    const YAML::Node node = stack.back();
    stack.pop_back();
    if (node.IsMap()) {
      std::map<std::string, int> seen;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar()) {
          const auto [at, fresh] = seen.emplace(it->first.Scalar(), line_of(it->first));
          if (!fresh)
            throw InputError(path, line_of(it->first),
                             excerpt(it->first.Scalar()) + ": repeats the key of line " + std::to_string(at->second) + " (one value per key)");
        }
        stack.push_back(it->second);
      }
    } else if (node.IsSequence()) {
      for (auto it = node.begin(); it != node.end(); ++it) stack.push_back(*it);
    }
  }
}

}  // namespace

Document load(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(path, root.IsDefined() ? line_of(root) : 0, "expected a map of keys at the top");
    reject_repeated_keys(path, root);
    return {path, root};
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax: " + e.msg);
  }
}

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

void fail(const Document& doc, const YAML::Node& node, const std::string& key, const std::string& message) {
  throw InputError(doc.path, line_of(node), key + ": " + message);
}

YAML::Node child(const Document& doc, const YAML::Node& map, const std::string& key, bool required) {
  if (!map.IsMap()) fail(doc, map, key, "expected a map here");
  YAML::Node value = map[key.substr(key.rfind('.') + 1)];  // "mission.drill_time_s": drill_time_s of this map
  if (!value.IsDefined() || value.IsNull()) {
    if (required) fail(doc, map, key, "missing (required)");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return value;
}

namespace {

double as_number(const Document& doc, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(doc, node, key, "expected a number");
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(doc, node, key, "expected a number, got '" + excerpt(node.Scalar()) + "'");
  }
  if (!std::isfinite(v)) fail(doc, node, key, "must be a finite number, got '" + excerpt(node.Scalar()) + "'");
  return v;
}

std::string range_text(double lo, double hi) {
  auto fmt = [](double x) {
    if (std::isinf(x)) return std::string(x < 0 ? "-inf" : "inf");
    std::string s = std::to_string(x);
    while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
      const bool dot = s.back() == '.';
      s.pop_back();
      if (dot) break;
    }
    return s;
  };
  return "[" + fmt(lo) + ", " + fmt(hi) + "]";
}

}  // namespace

double number(const Document& doc, const YAML::Node& map, const std::string& key, double fallback, double lo, double hi,
              bool required) {
  const YAML::Node node = child(doc, map, key, required);
  if (!node.IsDefined()) return fallback;
  const double v = as_number(doc, node, key);
  if (v < lo || v > hi) fail(doc, node, key, "must be in " + range_text(lo, hi) + ", got " + excerpt(node.Scalar()));
  return v;
}

long integer(const Document& doc, const YAML::Node& map, const std::string& key, long fallback, long lo, long hi,
             bool required) {
  const YAML::Node node = child(doc, map, key, required);
  if (!node.IsDefined()) return fallback;
  const double v = as_number(doc, node, key);
  if (v != std::floor(v)) fail(doc, node, key, "expected a whole number, got " + excerpt(node.Scalar()));
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail(doc, node, key, "must be in " + range_text(static_cast<double>(lo), static_cast<double>(hi)) + ", got " + excerpt(node.Scalar()));
  return static_cast<long>(v);
}

bool boolean(const Document& doc, const YAML::Node& map, const std::string& key, bool fallback) {
  const YAML::Node node = child(doc, map, key, false);
  if (!node.IsDefined()) return fallback;
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(doc, node, key, "expected true or false");
  }
}

std::string text(const Document& doc, const YAML::Node& map, const std::string& key, const std::string& fallback,
                 bool required) {
  const YAML::Node node = child(doc, map, key, required);
  if (!node.IsDefined()) return fallback;
  if (!node.IsScalar() || node.Scalar().empty()) fail(doc, node, key, "expected a non-empty text");
  if (!is_valid_utf8(node.Scalar())) fail(doc, node, key, "is not valid UTF-8");
  return node.Scalar();
}

std::vector<double> numbers(const Document& doc, const YAML::Node& map, const std::string& key, std::size_t count,
                            bool required) {
  const YAML::Node node = child(doc, map, key, required);
  if (!node.IsDefined()) return {};
  if (!node.IsSequence() || node.size() == 0 || (count > 0 && node.size() != count))
    fail(doc, node, key, count > 0 ? "expected a list of " + std::to_string(count) + " numbers" : "expected a list of numbers");
  std::vector<double> out;
  for (const YAML::Node& item : node) out.push_back(as_number(doc, item, key));
  return out;
}

std::vector<std::string> texts(const Document& doc, const YAML::Node& map, const std::string& key, bool required) {
  const YAML::Node node = child(doc, map, key, required);
  if (!node.IsDefined()) return {};
  if (!node.IsSequence() || node.size() == 0) fail(doc, node, key, "expected a non-empty list of names");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar() || item.Scalar().empty()) fail(doc, item, key, "expected a name");
    if (!is_valid_utf8(item.Scalar())) fail(doc, item, key, "is not valid UTF-8");
    out.push_back(item.Scalar());
  }
  return out;
}

void reject_unknown_keys(const Document& doc, const YAML::Node& map, const std::vector<std::string>& known,
                         const std::string& where) {
  if (!map.IsMap()) fail(doc, map, where, "expected a map here");
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      fail(doc, kv.first, (where.empty() ? "" : where + ".") + excerpt(key), "unknown key (known: " + joined(known) + ")");
    }
  }
}

std::string resolve_path(const Document& doc, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(doc.path).parent_path() / p).lexically_normal().string();
}

}  // namespace romie::yaml
