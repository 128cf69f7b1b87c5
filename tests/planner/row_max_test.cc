#include "planner/src/learning/row_max.h"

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

// may_move() and may_hold() may say yes too often, never too seldom: whenever a change moves the
// row's maximum or its column, may_move() said so before it; whenever a column holds the first
// maximum, may_hold() says so
TEST(RowMax, WarnsOfEveryChangeThatMovesTheMaximum) {
  const int n = 12;
  std::vector<std::vector<float>> table(n, std::vector<float>(n, 0.0f));
  RowMax rows(n);
  std::mt19937 rng(4);
  auto first_max = [&](int s) { return int(std::max_element(table[s].begin(), table[s].end()) - table[s].begin()); };
  long warned = 0;
  for (int step = 0; step < 20000; ++step) {
    const int s = int(rng() % n), a = int(rng() % n);
    const float v = float(int(rng() % 7) - 4);
    const int col = first_max(s);
    const float max = table[s][col];
    const bool warns = rows.may_move(s, a, v);
    table[s][a] = v;
    rows.changed(s, a, v);
    if (first_max(s) != col || table[s][first_max(s)] != max) {
      ASSERT_TRUE(warns) << "step " << step;
    }
    warned += warns;
    const int q = int(rng() % n);  // some rows stale, others fresh
    ASSERT_TRUE(rows.may_hold(q, first_max(q))) << "step " << step;
    if (rng() % 2) rows.argmax(q, [&](int c) { return table[q][c]; });
  }
  EXPECT_LT(warned, 20000);  // it does not simply always warn
}

TEST(RowMax, StartsAtColumnZeroOfAZeroTable) {
  RowMax rows(5);
  const std::vector<float> zeros(5, 0.0f);
  for (int s = 0; s < 5; ++s) EXPECT_EQ(rows.argmax(s, [&](int a) { return zeros[a]; }), 0);
}

}  // namespace
}  // namespace romie::planner
