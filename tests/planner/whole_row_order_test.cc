#include "planner/src/learning/whole_row_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "planner/test_rows.h"

namespace romie::planner {
namespace {

using testing::ranked;

// the first column outside `closed` in the rows' order, found by a scan; -1 if there is none
int best_open(const std::vector<float>& row, const WholeRowOrder::Set& closed) {
  int best = -1;
  for (int c = 0; c < int(row.size()); ++c)
    if (!(closed[c >> 6] >> (c & 63) & 1) && (best < 0 || row[c] > row[best])) best = c;
  return best;
}

// the AVX-512 forms where the processor has them, and the loops; both must answer alike
std::vector<bool> modes() {
  std::vector<bool> vectorised{false};
  if (WholeRowOrder(1).vectorised()) vectorised.push_back(true);
  return vectorised;
}

WholeRowOrder make(int n, bool vectorised) {
  WholeRowOrder order(n);
  if (!vectorised) order.use_loops();
  return order;
}

// a Q-learning-like history on up to three rows: keys start at zero, mostly fall by small steps,
// sometimes rise or jump, and are rounded so that ties keep occurring (-0 among them, which ties
// with 0). After every change each row's order must be its sorted row, place by place
void run_history(int n, bool vectorised, unsigned seed) {
  WholeRowOrder order = make(n, vectorised);
  const int rows = std::min(n, 3);  // an n x n table has n rows
  std::vector<std::vector<float>> table(rows, std::vector<float>(n, 0.0f));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> row_of(0, rows - 1), col_of(0, n - 1), kind(0, 9);
  std::uniform_real_distribution<float> step(-3.0f, 0.6f), jump(-40.0f, 1.0f);
  for (int k = 0; k < 3000; ++k) {
    const int s = row_of(rng), a = col_of(rng);
    const int how = kind(rng);
    float key = how == 0 ? std::round(jump(rng)) : std::round(table[s][a] + step(rng));
    if (how == 1 && key == 0.0f) key = -0.0f;
    order.changed(s, a, table[s].data(), key);  // before the write, as the learner calls it
    table[s][a] = key;
    const std::vector<int> want = ranked(table[s]);
    for (int r = 0; r < n; ++r)
      ASSERT_EQ(order.column(s, r), want[r]) << n << " columns, change " << k << ", place " << r
                                             << (vectorised ? " (AVX-512)" : " (loops)");
  }
}

TEST(WholeRowOrder, StaysTheSortedOrderOfItsRowUnderChanges) {
  for (bool vectorised : modes())
    for (int n : {1, 2, 5, 16, 17, 63, 64, 65, 100, 127, 128}) run_history(n, vectorised, unsigned(n));
}

// random keys with ties and random visited sets, from empty to full: the first open place's
// column is the scan's answer, and every place is closed exactly when the set is full
TEST(WholeRowOrder, FirstOpenPlaceHoldsTheBestColumnOutsideTheSet) {
  for (bool vectorised : modes())
    for (int n : {1, 3, 20, 64, 65, 99, 128}) {
      WholeRowOrder order = make(n, vectorised);
      std::vector<float> row(n, 0.0f);
      std::mt19937 rng(unsigned(7 * n));
      std::uniform_int_distribution<int> col_of(0, n - 1), value(-6, 0);
      for (int k = 0; k < 4 * n; ++k) {
        const int a = col_of(rng);
        const float key = float(value(rng));
        order.changed(0, a, row.data(), key);
        row[a] = key;
      }
      for (int k = 0; k < 400; ++k) {
        WholeRowOrder::Set closed = {0, 0};
        std::bernoulli_distribution in(double(k % 11) / 10.0);  // from none to every column
        for (int c = 0; c < n; ++c)
          if (in(rng)) closed[c >> 6] |= std::uint64_t(1) << (c & 63);
        const int want = best_open(row, closed), r = order.first_open(0, closed);
        if (want < 0)
          EXPECT_EQ(r, -1) << n << " columns, all closed" << (vectorised ? " (AVX-512)" : " (loops)");
        else
          ASSERT_TRUE(r >= 0 && order.column(0, r) == want)
              << n << " columns, set " << k << ": place " << r << (vectorised ? " (AVX-512)" : " (loops)");
      }
    }
}

}  // namespace
}  // namespace romie::planner
