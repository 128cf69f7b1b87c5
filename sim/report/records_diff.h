// Are two run directories of the same scenario and seed the same records? `romie check --repeat`
// asks it of every scenario (determinism, instead of retries). Wall-time fields of metrics.json
// aside, every file must be byte-identical (report.html and summary.md, made from the records
// with the wall time in them, are not compared); the answer names the first difference as a person
// reads it: the file, the line, and the event or sample there.
#pragma once

#include <optional>
#include <string>

namespace romie::sim {

// nullopt when the same; otherwise "events.jsonl line 41 (drill_start at t 1520.3 s): {...} vs {...}"
std::optional<std::string> first_difference(const std::string& dir_a, const std::string& dir_b);

}  // namespace romie::sim
