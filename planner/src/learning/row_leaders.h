// The leading entries of every row of an n x n table: per row, up to K columns that are exactly
// the first ones of the row in the order (key high to low, ties to the lower column). Every
// column not listed comes after every listed one, so the first listed column a predicate accepts
// is the row's first accepted column; only when none is accepted must the caller scan the row.
// Q-learning's greedy choice finds its action among the first 64 of its row in about 96 % of
// steps (ity_500, second half of training), and a row's entry changes by a small step at a time.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

namespace romie::planner {

class RowLeaders {
 public:
  static constexpr int kLeaders = 64;

  RowLeaders(int n, int capacity = kLeaders)
      : n_(n), k_(std::min(n, capacity)), count_(n, 0), col_(size_t(n) * k_), order_(size_t(n) * k_) {}

  int capacity() const { return k_; }
  int count(int s) const { return count_[s]; }
  int column(int s, int r) const { return col_[idx(s, r)]; }
  // asks the cache for the head of row s's list, ahead of a lookup
  void prefetch(int s) const { __builtin_prefetch(&col_[idx(s, 0)]); }

  // refills row s from key(column) over all its columns
  template <class Key>
  void rebuild(int s, Key key) {
    scratch_.resize(n_);
    for (int c = 0; c < n_; ++c) scratch_[c] = order(key(c), c);
    std::nth_element(scratch_.begin(), scratch_.begin() + (k_ - 1), scratch_.end(), std::greater<>());
    std::sort(scratch_.begin(), scratch_.begin() + k_, std::greater<>());
    for (int r = 0; r < k_; ++r) place(s, r, scratch_[r]);
    count_[s] = k_;
  }

  // the place in the list of row s's first listed column that `accept` takes (column() gives
  // the column); -1 when the list has none, in which case the answer, if any, lies beyond the
  // list unless the list holds the whole row
  template <class Accept>
  int first_rank(int s, Accept accept) const {
    const int* c = &col_[idx(s, 0)];
    for (int r = 0, m = count_[s]; r < m; ++r)
      if (accept(c[r])) return r;
    return -1;
  }
  bool complete(int s) const { return count_[s] == n_; }

  static constexpr int kUnknown = -2, kUnlisted = -1;
  // column a of row s now has key k (every other key unchanged). `rank`: a's place in the list
  // if the caller knows it (from first_rank), kUnlisted if it knows a is not listed
  void changed(int s, int a, float k, int rank = kUnknown) {
    int* c = &col_[idx(s, 0)];
    std::uint64_t* v = &order_[idx(s, 0)];
    const std::uint64_t x = order(k, a);
    const int m = count_[s];
    int p = rank == kUnlisted ? m : rank;
    if (rank == kUnknown)
      for (p = 0; p < m && c[p] != a;) ++p;
    if (p == m) {  // unlisted: it joins only if it now comes before the last listed column
      if (m == 0 || x < v[m - 1]) return;
      int q = m == k_ ? m - 1 : m;  // a full list loses its last, which stays behind the list
      for (; q > 0 && x > v[q - 1]; --q) c[q] = c[q - 1], v[q] = v[q - 1];
      c[q] = a, v[q] = x;
      count_[s] = m == k_ ? m : m + 1;
      return;
    }
    const std::uint64_t old = v[p];
    int q = p;
    for (; q > 0 && x > v[q - 1]; --q) c[q] = c[q - 1], v[q] = v[q - 1];
    if (q == p)
      for (; q + 1 < m && v[q + 1] > x; ++q) c[q] = c[q + 1], v[q] = v[q + 1];
    c[q] = a, v[q] = x;
    // fallen to the last place, a may now come after columns beyond the list: it leaves
    if (q == m - 1 && x < old && m < n_) count_[s] = m - 1;
  }

 private:
  // the list's order as one unsigned integer, higher first: the key's bits made to sort as the
  // float does (negative ones flipped; a zero's sign dropped, as -0 == +0), then the column
  // reversed, so that ties go to the lower column. One integer comparison instead of three
  // float and integer ones, with their branches, at each place an entry moves by
  static std::uint64_t order(float key, int col) {
    std::uint32_t u;
    const float k = key + 0.0f;
    std::memcpy(&u, &k, sizeof u);
    u = u >> 31 ? ~u : u | 0x80000000u;
    return std::uint64_t(u) << 32 | ~std::uint32_t(col);
  }
  void place(int s, int r, std::uint64_t x) {
    order_[idx(s, r)] = x;
    col_[idx(s, r)] = int(~std::uint32_t(x));
  }
  size_t idx(int s, int r) const { return static_cast<size_t>(s) * k_ + r; }
  int n_, k_;
  std::vector<int> count_;
  std::vector<int> col_;
  std::vector<std::uint64_t> order_;
  std::vector<std::uint64_t> scratch_;
};

}  // namespace romie::planner
