// The list `romie check` runs: scenario files and folders of them expanded in a fixed order (as
// given; a folder's *.yaml by name), each with its name, then sliced into shards. Every machine
// that expands the same arguments gets the same list, so shard I/N on one runner and J/N on
// another never overlap and together cover it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace romie::tools {

struct ListedScenario {
  std::size_t index = 0;   // its place in the whole list
  std::string path, name;  // the file, and the scenario's name (the file's stem if it would not load)
  std::string load_error;  // why it would not load ("" when it did)
  std::vector<std::string> sets;  // KEY=VALUE set over the file (a sweep's variant), as romie run --set
};

// throws InputError naming the argument when a path does not exist, a folder holds no scenario,
// or two scenarios share a name (their run directories would collide)
std::vector<ListedScenario> scenario_list(const std::vector<std::string>& args);

struct Shard {
  std::size_t i = 1, n = 1;  // the i-th of n, 1-based
};
// "I/N" with 1 <= I <= N; throws InputError naming --shard
Shard parse_shard(const std::string& text);
// every n-th scenario from the i-th: round robin, so long and short ones spread over the shards
std::vector<ListedScenario> in_shard(const std::vector<ListedScenario>& list, const Shard& shard);

}  // namespace romie::tools
