#include "planner/src/learning/row_leaders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "planner/test_rows.h"

namespace romie::planner {
namespace {

using testing::ranked;

// after every change the list must be exactly the first count() columns of the ranked row
void expect_prefix(const RowLeaders& lead, int s, const std::vector<float>& row) {
  const std::vector<int> order = ranked(row);
  ASSERT_LE(lead.count(s), lead.capacity());
  for (int r = 0; r < lead.count(s); ++r) ASSERT_EQ(lead.column(s, r), order[r]) << "rank " << r;
}

// a Q-learning-like history: keys start equal and mostly fall by small steps, sometimes rise,
// and are rounded so that ties keep occurring. `tell_rank`: every change says where the column
// stands in the list (or that it is not listed), as Q-learning's greedy steps do
void run_history(int n, int capacity, unsigned seed, bool tell_rank = false) {
  RowLeaders lead(n, capacity);
  std::vector<std::vector<float>> table(2, std::vector<float>(n, 0.0f));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> row_of(0, 1), col_of(0, n - 1);
  std::uniform_real_distribution<float> step(-3.0f, 0.6f);
  for (int s = 0; s < 2; ++s) lead.rebuild(s, [&](int c) { return table[s][c]; });
  for (int k = 0; k < 4000; ++k) {
    const int s = row_of(rng), a = col_of(rng);
    table[s][a] = std::round(table[s][a] + step(rng));
    int rank = RowLeaders::kUnknown;
    if (tell_rank) {
      rank = RowLeaders::kUnlisted;
      for (int r = 0; r < lead.count(s); ++r)
        if (lead.column(s, r) == a) rank = r;
    }
    lead.changed(s, a, table[s][a], rank);
    expect_prefix(lead, s, table[s]);
    if (lead.count(s) == 0) lead.rebuild(s, [&](int c) { return table[s][c]; });
    ASSERT_EQ(lead.column(s, 0), ranked(table[s])[0]);
  }
}

TEST(RowLeaders, StayTheExactLeadersOfTheirRowUnderSmallChanges) {
  run_history(200, 16, 1);
  run_history(200, 64, 2);
  run_history(40, 64, 3);  // the list holds the whole row
  run_history(17, 16, 4);
  run_history(200, 16, 5, true);
  run_history(40, 64, 6, true);
}

TEST(RowLeaders, FirstAcceptedLeaderIsTheFirstAcceptedColumnOfTheRow) {
  const int n = 300;
  RowLeaders lead(n, 32);
  std::vector<float> row(n);
  std::mt19937 rng(7);
  for (float& x : row) x = static_cast<float>(std::uniform_int_distribution<int>(-50, 0)(rng));
  lead.rebuild(0, [&](int c) { return row[c]; });
  const std::vector<int> order = ranked(row);
  std::vector<char> open(n, 1);
  // close the ranked columns one by one: the leaders answer while an open one is listed, then
  // report that the answer lies beyond them
  for (int r = 0; r < n; ++r) {
    const int rank = lead.first_rank(0, [&](int c) { return open[c] != 0; });
    const int got = rank < 0 ? -1 : lead.column(0, rank);
    if (r < lead.count(0)) {
      EXPECT_EQ(got, order[r]);
    } else {
      EXPECT_EQ(got, -1);
      EXPECT_FALSE(lead.complete(0));
    }
    open[order[r]] = 0;
  }
}

TEST(RowLeaders, AFallenLastLeaderLeavesRatherThanStandBeforeUnlistedColumns) {
  // row 0: keys 5 4 3 2 1 0, two leaders (columns 0 and 1); column 1 falls to 2.5, behind
  // column 2 (key 3) that is not listed: it must leave the list
  std::vector<float> row{5, 4, 3, 2, 1, 0};
  RowLeaders lead(6, 2);
  lead.rebuild(0, [&](int c) { return row[c]; });
  ASSERT_EQ(lead.count(0), 2);
  row[1] = 2.5f;
  lead.changed(0, 1, row[1]);
  EXPECT_EQ(lead.count(0), 1);
  EXPECT_EQ(lead.column(0, 0), 0);
  // column 4 rises to 6, ahead of everything: it joins in front
  row[4] = 6.0f;
  lead.changed(0, 4, row[4]);
  EXPECT_EQ(lead.count(0), 2);
  EXPECT_EQ(lead.column(0, 0), 4);
  EXPECT_EQ(lead.column(0, 1), 0);
}

// the order the list keeps is the float order: negative keys below positive ones, -0 tied with
// +0 (so the lower column first), -inf behind everything, and a key that moves between them moves
TEST(RowLeaders, OrderKeysAsFloatsCompareAcrossSignsZerosAndInfinity) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> row{-inf, -0.0f, -0.5f, 0.0f, 2.0f, -inf, -1e-30f, 1e-30f, -7.0f};
  RowLeaders lead(9, 9);
  lead.rebuild(0, [&](int c) { return row[c]; });
  expect_prefix(lead, 0, row);
  EXPECT_EQ(lead.column(0, 0), 4);
  EXPECT_EQ(lead.column(0, 2), 1);  // -0 at column 1 before +0 at column 3
  EXPECT_EQ(lead.column(0, 3), 3);
  EXPECT_EQ(lead.column(0, 8), 5);
  for (const auto& [c, k] : {std::pair{0, -3.0f}, std::pair{3, 1.0f}, std::pair{4, -inf}, std::pair{2, 0.0f}}) {
    row[c] = k;
    lead.changed(0, c, k);
    expect_prefix(lead, 0, row);
  }
}

}  // namespace
}  // namespace romie::planner
