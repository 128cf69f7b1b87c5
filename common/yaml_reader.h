// Typed reads from YAML with the file and line of every bad field (yaml-cpp marks), so robot,
// world and scenario files all report errors the same way: "FILE:LINE: key: what is wrong".
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/input_error.h"

namespace romie::yaml {

// a loaded YAML document and the path it came from (for messages and relative paths)
struct Document {
  std::string path;
  YAML::Node root;
};

// load and parse a YAML file; throws InputError on a missing file or a syntax error
Document load(const std::string& path);

// 1-based line of a node (0 when the node has no mark, e.g. it is absent)
int line_of(const YAML::Node& node);

// throws InputError naming `key` at the node's line
[[noreturn]] void fail(const Document& doc, const YAML::Node& node, const std::string& key, const std::string& message);

// the child `key` of a map node; throws if `node` is not a map or (when required) lacks `key`.
// Every reader below takes the key's whole path ("mission.drill_time_s"), reads its last part
// from `map` and names the whole path in its messages, so every file reports keys one way
YAML::Node child(const Document& doc, const YAML::Node& map, const std::string& key, bool required);

// a finite number in [lo, hi]; `fallback` when the key is absent and not required
double number(const Document& doc, const YAML::Node& map, const std::string& key, double fallback, double lo, double hi,
              bool required = false);
long integer(const Document& doc, const YAML::Node& map, const std::string& key, long fallback, long lo, long hi,
             bool required = false);
bool boolean(const Document& doc, const YAML::Node& map, const std::string& key, bool fallback);
std::string text(const Document& doc, const YAML::Node& map, const std::string& key, const std::string& fallback,
                 bool required = false);
// a sequence of exactly `count` finite numbers (count 0: any non-empty length)
std::vector<double> numbers(const Document& doc, const YAML::Node& map, const std::string& key, std::size_t count,
                            bool required);
std::vector<std::string> texts(const Document& doc, const YAML::Node& map, const std::string& key, bool required);

// keys of `map` not in `known` are errors (a typo must not be silently ignored)
void reject_unknown_keys(const Document& doc, const YAML::Node& map, const std::vector<std::string>& known,
                         const std::string& where);

// `relative` resolved against the directory of the document
std::string resolve_path(const Document& doc, const std::string& relative);

// a file the document names under the top-level `key`: its name as written and as resolved
struct NamedFile {
  std::string given, resolved;
};

// `load(file)` for the file named under `key` (required); an error about that file as a whole
// (it cannot be opened, it is a folder) says where its name came from
// ("scenario.yaml:2: world: worlds/x.yaml: cannot open file"); errors inside it pass unchanged
template <class Load>
auto load_named(const Document& doc, const std::string& key, Load load) {
  const std::string given = text(doc, doc.root, key, "", true);
  const NamedFile named{given, resolve_path(doc, given)};
  try {
    return load(named);
  } catch (const InputError& e) {
    if (e.where() != named.resolved || e.line() > 0) throw;
    fail(doc, doc.root[key], key, named.given + ": " + e.message());
  }
}

}  // namespace romie::yaml
