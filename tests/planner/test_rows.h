// Helpers for the tests of the Q tables' row orders (row_leaders.h, whole_row_order.h).
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

namespace romie::planner::testing {

// the row's columns in the order both keep: key high to low, ties to the lower column
inline std::vector<int> ranked(const std::vector<float>& row) {
  std::vector<int> cols(row.size());
  std::iota(cols.begin(), cols.end(), 0);
  std::stable_sort(cols.begin(), cols.end(), [&](int a, int b) { return row[a] > row[b]; });
  return cols;
}

}  // namespace romie::planner::testing
