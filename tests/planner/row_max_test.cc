#include "planner/row_max.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace romie::planner {
namespace {

// after every change of one entry the kept argmax is the row's first maximum, and the kept
// maximum its value; changes raise and lower entries, the maximum's own among them, and leave ties
TEST(RowMax, StaysTheFirstMaximumOfEveryRowUnderSingleChanges) {
  const int n = 40;
  std::vector<std::vector<float>> table(n, std::vector<float>(n, 0.0f));
  RowMax rows(n);
  std::mt19937 rng(9);
  for (int step = 0; step < 20000; ++step) {
    const int s = int(rng() % n);
    std::vector<float>& row = table[s];
    // a third of the changes hit the current maximum, the rest any column
    const int a = rng() % 3 == 0 ? int(std::max_element(row.begin(), row.end()) - row.begin()) : int(rng() % n);
    row[a] = float(int(rng() % 7) - 4);  // few values, so ties keep occurring; some above zero
    rows.changed(s, a, row[a]);
    const int q = int(rng() % n);
    ASSERT_EQ(rows.argmax(q, [&](int a) { return table[q][a]; }), int(std::max_element(table[q].begin(), table[q].end()) - table[q].begin()))
        << "step " << step;
    ASSERT_EQ(rows.max(q), *std::max_element(table[q].begin(), table[q].end())) << "step " << step;
  }
}

TEST(RowMax, StartsAtColumnZeroOfAZeroTable) {
  RowMax rows(5);
  const std::vector<float> zeros(5, 0.0f);
  for (int s = 0; s < 5; ++s) EXPECT_EQ(rows.argmax(s, [&](int a) { return zeros[a]; }), 0);
}

}  // namespace
}  // namespace romie::planner
