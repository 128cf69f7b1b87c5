#include "planner/array_tour.h"

#include <gtest/gtest.h>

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

TEST(ArrayTour, SwapRunsAndReverseRunWorkAcrossTheArrayEnd) {
  ArrayTour t({0, 1, 2, 3, 4, 5, 6, 7});
  t.swap_runs(6, 7, 2);  // runs 6 7 | 0 1 2 (wrapping) -> 0 1 2 6 7
  std::vector<int> order;
  for (int c = 5, k = 0; k < 8; ++k, c = t.next(c)) order.push_back(c);
  EXPECT_EQ(order, (std::vector<int>{5, 0, 1, 2, 6, 7, 3, 4}));
  t.reverse_run(6, 3);  // 6 7 3 -> 3 7 6
  order.clear();
  for (int c = 5, k = 0; k < 8; ++k, c = t.next(c)) order.push_back(c);
  EXPECT_EQ(order, (std::vector<int>{5, 0, 1, 2, 3, 7, 6, 4}));
}

TEST(ArrayTour, JournalUndoesEverything) {
  const std::vector<int> start{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  ArrayTour t(start);
  t.clear_journal();
  t.two_opt_move(1, 6);
  const size_t mark = t.mark();
  t.swap_runs(7, 9, 3);  // across the array end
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
