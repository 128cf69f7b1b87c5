#include "planner/src/tours/array_tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace romie::planner {
namespace {

bool adjacent(const ArrayTour& t, int a, int b) { return t.next(a) == b || t.prev(a) == b; }

TEST(ArrayTour, TwoOptMoveReplacesTwoEdges) {
  for (int c : {3, 6}) {  // a short inner side and a long one (the complement is reversed)
    ArrayTour t({0, 1, 2, 3, 4, 5, 6, 7});
    const int d = t.next(c);
    t.two_opt_move(0, c);  // edges (0,1), (c,d) -> (0,c), (1,d)
    EXPECT_TRUE(adjacent(t, 0, c));
    EXPECT_TRUE(adjacent(t, 1, d));
    EXPECT_FALSE(adjacent(t, 0, 1));
    for (int k = 0; k < 8; ++k) EXPECT_EQ(t.pos(t.at(k)), k);
  }
}

TEST(ArrayTour, ReverseRunWorksAcrossTheArrayEnd) {
  ArrayTour t({0, 1, 2, 3, 4, 5, 6, 7});
  t.reverse_run(6, 1);  // 6 7 0 1 (wrapping) -> 1 0 7 6
  std::vector<int> order;
  for (int c = 5, k = 0; k < 8; ++k, c = t.next(c)) order.push_back(c);
  EXPECT_EQ(order, (std::vector<int>{5, 1, 0, 7, 6, 2, 3, 4}));
}

// every cyclic run, wrapping or not, odd or even length, against a plain copy-and-reverse
TEST(ArrayTour, ReverseRunMatchesAPlainReversalForEveryRun) {
  for (int n : {5, 8, 13}) {
    std::vector<int> start(n);
    for (int k = 0; k < n; ++k) start[k] = k;
    std::mt19937 rng(n);
    std::shuffle(start.begin(), start.end(), rng);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        ArrayTour t(start);
        t.reverse_run(start[i], start[j]);
        std::vector<int> want = start;
        const int len = (j - i + n) % n + 1;
        std::vector<int> run;
        for (int k = 0; k < len; ++k) run.push_back(start[(i + k) % n]);
        std::reverse(run.begin(), run.end());
        for (int k = 0; k < len; ++k) want[(i + k) % n] = run[k];
        EXPECT_EQ(t.nodes(), want) << "n " << n << " run " << i << ".." << j;
        for (int k = 0; k < n; ++k) EXPECT_EQ(t.pos(t.at(k)), k);
        t.undo_journal();
        EXPECT_EQ(t.nodes(), start);
      }
  }
}

TEST(ArrayTour, JournalUndoesEverything) {
  const std::vector<int> start{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  ArrayTour t(start);
  t.clear_journal();
  t.two_opt_move(1, 6);
  const size_t mark = t.mark();
  t.reverse_run(7, 3);  // across the array end
  t.swap_nodes(2, 9);
  t.undo_to(mark);
  ArrayTour u(start);
  u.two_opt_move(1, 6);
  EXPECT_EQ(t.nodes(), u.nodes());
  t.undo_journal();
  EXPECT_EQ(t.nodes(), start);
}

}  // namespace
}  // namespace romie::planner
