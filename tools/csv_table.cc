#include "tools/csv_table.h"

#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace romie::tools {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string cell;
  while (std::getline(in, cell, sep)) out.push_back(cell);
  return out;
}

}  // namespace

std::vector<CsvRow> read_table(const std::string& path, const char* option) {
  std::vector<CsvRow> rows;
  std::ifstream in(path);
  if (!in && option) throw InputError(path, 0, std::string("cannot open file (") + option + ")");
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto header = split(line, ',');
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto cells = split(line, ',');
    CsvRow row;
    for (size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace romie::tools
