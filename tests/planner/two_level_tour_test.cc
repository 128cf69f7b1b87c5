#include "planner/src/tours/two_level_tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "planner/src/tours/array_tour.h"

namespace romie::planner {
namespace {

std::vector<int> shuffled(int n, unsigned seed) {
  std::vector<int> t(n);
  for (int k = 0; k < n; ++k) t[k] = k;
  std::mt19937 rng(seed);
  std::shuffle(t.begin(), t.end(), rng);
  return t;
}

// the tour read forward from node `from`
template <class Tour>
std::vector<int> read_from(const Tour& t, int from) {
  std::vector<int> order;
  for (int k = 0, c = from; k < t.size(); ++k, c = t.next(c)) order.push_back(c);
  return order;
}

// the same random run reversed on both
void reverse_random_run(ArrayTour& want, TwoLevelTour& got, std::mt19937& rng) {
  const int n = want.size();
  const int first = static_cast<int>(rng() % n), last = static_cast<int>(rng() % n);
  want.reverse_run(first, last);
  got.reverse_run(first, last);
}

// the same order, read from the same node, in the same direction
void expect_same_tour(const ArrayTour& want, const TwoLevelTour& got, const std::string& where) {
  const int n = want.size();
  for (int c = 0; c < n; ++c) {
    ASSERT_EQ(got.next(c), want.next(c)) << where << " node " << c;
    ASSERT_EQ(got.prev(c), want.prev(c)) << where << " node " << c;
  }
  const std::vector<int> order = got.nodes();
  ASSERT_EQ(static_cast<int>(order.size()), n) << where;
  for (int p = 0; p < n; ++p) {
    ASSERT_EQ(got.pos(order[p]), p) << where;
    ASSERT_EQ(got.at(p), order[p]) << where;
  }
}

// exact reversals of random runs, from single nodes to the whole tour, with every segment
// size from one node up, against ArrayTour's reversals; and the journal taking them back
TEST(TwoLevelTour, ReversesExactlyTheRunsAnArrayReverses) {
  for (int n : {5, 8, 13, 40, 101}) {
    for (int size : {1, 2, 3, 5, 0}) {
      const std::vector<int> start = shuffled(n, n * 7 + size);
      ArrayTour want(start);
      TwoLevelTour got(start, size);
      const std::string where = "n " + std::to_string(n) + " segment " + std::to_string(size);
      expect_same_tour(want, got, where);
      std::mt19937 rng(n + 100 * size);
      size_t mark_want = 0, mark_got = 0;
      for (int op = 0; op < 400; ++op) {
        reverse_random_run(want, got, rng);
        expect_same_tour(want, got, where + " op " + std::to_string(op));
        if (op == 200) mark_want = want.mark(), mark_got = got.mark();
      }
      want.undo_to(mark_want);
      got.undo_to(mark_got);
      expect_same_tour(want, got, where + " undone to the mark");
      got.undo_journal();
      EXPECT_EQ(read_from(got, start[0]), start) << where;
    }
  }
}

TEST(TwoLevelTour, BetweenAgreesWithTheArray) {
  const int n = 60;
  const std::vector<int> start = shuffled(n, 3);
  ArrayTour want(start);
  TwoLevelTour got(start, 4);
  std::mt19937 rng(5);
  for (int op = 0; op < 200; ++op) {
    reverse_random_run(want, got, rng);
    for (int q = 0; q < 50; ++q) {
      const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n), c = static_cast<int>(rng() % n);
      ASSERT_EQ(got.between(a, b, c), want.between(a, b, c)) << a << " " << b << " " << c << " op " << op;
    }
  }
}

// a 2-opt move may reverse either side; the tour's edges are what must agree
TEST(TwoLevelTour, TwoOptMovesMakeTheArraysEdges) {
  const int n = 500;
  const std::vector<int> start = shuffled(n, 11);
  ArrayTour want(start);
  TwoLevelTour got(start);
  std::mt19937 rng(13);
  for (int op = 0; op < 3000; ++op) {
    const int a = static_cast<int>(rng() % n), c = static_cast<int>(rng() % n);
    if (a == c) continue;
    // the same two edges, whichever way each tour reads
    if (want.next(a) == got.next(a)) want.two_opt_move(a, c);
    else want.two_opt_move(want.prev(c), want.prev(a));
    got.two_opt_move(a, c);
    for (int v = 0; v < n; v += 7) {
      const int x = want.next(v), y = want.prev(v);
      ASSERT_TRUE((got.next(v) == x && got.prev(v) == y) || (got.next(v) == y && got.prev(v) == x)) << "op " << op;
    }
  }
}

// segments drift as split pieces move to their neighbours: one that reaches an end of its room
// is moved to the middle of it, and one that grows too large makes the tour rebuild them all.
// Neither may change the order or the journal's meaning
TEST(TwoLevelTour, RecentresAndRebuildsDriftedSegmentsWithoutChangingTheTour) {
  const int n = 200;
  const std::vector<int> start = shuffled(n, 17);
  ArrayTour want(start);
  TwoLevelTour got(start, 3);
  std::mt19937 rng(19);
  for (int op = 0; op < 20000; ++op) {
    reverse_random_run(want, got, rng);
  }
  EXPECT_GT(got.rebuilds(), 0);
  EXPECT_GT(got.recentres(), 0);
  expect_same_tour(want, got, "after the rebuilds");
  got.undo_journal();
  EXPECT_EQ(read_from(got, start[0]), start);
}

}  // namespace
}  // namespace romie::planner
