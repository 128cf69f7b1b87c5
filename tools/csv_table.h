// Small CSV tables with a header (reference.csv, study_results.csv), read as one map per row,
// for the benchmark drivers.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace romie::tools {

using CsvRow = std::map<std::string, std::string>;

// the rows of `path`, keyed by the header's names; empty when the file is absent, unless an
// option named it (`option`, else null), which is bad input (InputError naming the file)
std::vector<CsvRow> read_table(const std::string& path, const char* option);

}  // namespace romie::tools
