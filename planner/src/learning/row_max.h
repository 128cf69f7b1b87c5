// The maximum of every row of an n x n table and its first column (ties to the lower column),
// kept under changes of one entry at a time. A change that reaches the maximum updates it at
// once; one that lowers the column holding it marks the row stale, and the next query rescans
// the row. Q-learning's bootstrap asks for the argmax of a row whose maximum seldom moves: with
// rewards of minus a distance and a zero start every entry stays <= 0, and a row's maximum is
// the zero of an action not yet taken (or the diagonal's, never taken).
#pragma once

#include <vector>

namespace romie::planner {

class RowMax {
 public:
  // a table of n x n zeros
  explicit RowMax(int n) : n_(n), col_(n, 0), max_(n, 0.0f), stale_(n, 0) {}

  // first column of row s holding its maximum; entry(a) gives the row's column a
  template <class Entry>
  int argmax(int s, Entry entry) {
    if (stale_[s]) {
      int c = 0;
      float m = entry(0);
      for (int a = 1; a < n_; ++a)
        if (const float v = entry(a); v > m) c = a, m = v;
      col_[s] = c, max_[s] = m, stale_[s] = 0;
    }
    return col_[s];
  }

  // the maximum of row s as of the last argmax(s) call, and kept since
  float max(int s) const { return max_[s]; }

  // whether entry (s, a) taking value v may move row s's maximum or its column (before changed())
  bool may_move(int s, int a, float v) const { return stale_[s] || v >= max_[s] || a == col_[s]; }
  // whether column a of row s may be the row's first maximum
  bool may_hold(int s, int a) const { return stale_[s] || a == col_[s]; }

  // entry (s, a) now holds v
  void changed(int s, int a, float v) {
    if (stale_[s]) return;
    if (v > max_[s] || (v == max_[s] && a < col_[s])) col_[s] = a, max_[s] = v;
    else if (a == col_[s] && v < max_[s]) stale_[s] = 1;
  }

 private:
  int n_;
  std::vector<int> col_;
  std::vector<float> max_;
  std::vector<char> stale_;
};

}  // namespace romie::planner
