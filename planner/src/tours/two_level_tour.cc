#include "planner/src/tours/two_level_tour.h"

#include <algorithm>
#include <cmath>

namespace romie::planner {
namespace {

// a segment that grows past this many times the nominal size triggers a rebuild once the
// reversal is done: the pieces moved at splits make sizes drift
constexpr int kOversize = 4;

// segments of 2 sqrt(n) nodes, 200 at 10 000 sites. A sweep from 0.5 to 6 sqrt(n) on 10 000
// sites: a corridor ran fastest at 2 (23.7 s, against 25.8 at 1, 24.4 at 3, 30.5 at 6), a
// uniform field within noise from 1 to 6 (17-19 s)
constexpr double kSizePerRootN = 2.0;

}  // namespace

TwoLevelTour::TwoLevelTour(const std::vector<int>& tour, int segment_size)
    : n_(static_cast<int>(tour.size())), place_(tour.size()) {
  segment_size_ = segment_size > 0 ? segment_size : std::max(8, static_cast<int>(std::lround(kSizePerRootN * std::sqrt(n_))));
  build(tour);
}

void TwoLevelTour::build(const std::vector<int>& tour) {
  const int count = std::max(1, (n_ + segment_size_ - 1) / segment_size_);
  // within one reversal a segment of at most kOversize nominal sizes can take two pieces, each
  // at most as large as a segment of that size after the first piece: it stays within three
  // times the limit, so a stretch of four always has room after re-centring
  stretch_ = 4 * kOversize * segment_size_;
  buf_.assign(static_cast<size_t>(count) * stretch_, -1);
  segs_.assign(count, Segment{});
  by_rank_.resize(count);
  for (int k = 0; k < count; ++k) {
    Segment& s = segs_[k];
    const long from = static_cast<long>(k) * n_ / count, to = static_cast<long>(k + 1) * n_ / count;
    s.lo = k * stretch_ + (stretch_ - static_cast<int>(to - from)) / 2;
    s.hi = s.lo;
    for (long i = from; i < to; ++i) place_[tour[i]] = {k, s.hi}, buf_[s.hi++] = tour[i];
    s.rank = k, s.next = (k + 1) % count, s.prev = (k + count - 1) % count;
    by_rank_[k] = k;
  }
  reversed_ = false;
  oversized_ = false;
}

int TwoLevelTour::pos(int c) const {
  int raw = offset(c);
  for (int r = 0; r < segs_[place_[c].seg].rank; ++r) raw += segs_[by_rank_[r]].size();
  return reversed_ ? (n_ - raw) % n_ : raw;
}

int TwoLevelTour::at(int p) const {
  int raw = reversed_ ? (n_ - p) % n_ : p;
  int r = 0;
  while (raw >= segs_[by_rank_[r]].size()) raw -= segs_[by_rank_[r++]].size();
  const Segment& s = segs_[by_rank_[r]];
  return buf_[s.reversed ? s.hi - 1 - raw : s.lo + raw];
}

std::vector<int> TwoLevelTour::nodes() const {
  std::vector<int> out;
  out.reserve(n_);
  for (int k = 0, c = at(0); k < n_; ++k, c = next(c)) out.push_back(c);
  return out;
}

void TwoLevelTour::reverse_run(int first, int last) {
  journal_.emplace_back(first, last);
  flip(first, last);
}

void TwoLevelTour::undo_to(size_t mark) {
  while (journal_.size() > mark) {
    const auto [first, last] = journal_.back();
    journal_.pop_back();
    flip(last, first);  // the run now reads last .. first
  }
}

void TwoLevelTour::flip(int first, int last) {
  if (first == last) return;
  // the same nodes in raw order: a .. b
  const int a = reversed_ ? last : first, b = reversed_ ? first : last;
  if (place_[a].seg == place_[b].seg && offset(a) <= offset(b)) {  // most runs LK reverses: inside one segment
    reverse_inside(place_[a].seg, a, b);
    return;
  }
  const int c = raw_next(b);
  if (c == a) {  // the whole tour: it reads backwards
    reversed_ = !reversed_;
    return;
  }
  // reversing the rest of the ring, c .. d, and reading the whole tour backwards gives the same
  // order: whichever touches fewer segments
  const int d = raw_prev(a);
  if (span(c, d) < span(a, b)) {
    raw_reverse(c, d);
    reversed_ = !reversed_;
  } else {
    raw_reverse(a, b);
  }
  if (oversized_) build(nodes()), ++rebuilds_;
}

// the raw run a .. b, which does not wrap around the ring
void TwoLevelTour::raw_reverse(int a, int b) {
  if (place_[a].seg != place_[b].seg) split_before(a);
  if (place_[a].seg != place_[b].seg) split_after(b, place_[a].seg);
  if (place_[a].seg == place_[b].seg) reverse_inside(place_[a].seg, a, b);
  else reverse_segments(place_[a].seg, place_[b].seg);
}

void TwoLevelTour::reverse_inside(int s, int a, int b) {
  Segment& g = segs_[s];
  if (offset(a) == 0 && offset(b) == g.size() - 1) {
    g.reversed = !g.reversed;
    return;
  }
  int i = place_[a].idx, j = place_[b].idx;
  if (i > j) std::swap(i, j);
  for (; i < j; ++i, --j) {
    const int x = buf_[i], y = buf_[j];
    buf_[i] = y, place_[y].idx = i;
    buf_[j] = x, place_[x].idx = j;
  }
}

// makes a the raw head of a segment: the smaller side of it moves to the neighbour
void TwoLevelTour::split_before(int a) {
  const int s = place_[a].seg, o = offset(a), size = segs_[s].size();
  if (o == 0) return;
  if (o <= size - o) move_piece(s, 0, o - 1, segs_[s].prev, true);
  else move_piece(s, o, size - 1, segs_[s].next, false);
}

// makes b the raw tail of a segment, never putting nodes in front of segment keep_head_of's head
void TwoLevelTour::split_after(int b, int keep_head_of) {
  const int s = place_[b].seg, o = offset(b), size = segs_[s].size();
  if (o == size - 1) return;
  if (size - 1 - o <= o + 1 && segs_[s].next != keep_head_of) move_piece(s, o + 1, size - 1, segs_[s].next, false);
  else move_piece(s, 0, o, segs_[s].prev, true);
}

void TwoLevelTour::move_piece(int from, int lo, int hi, int to, bool to_tail) {
  Segment& f = segs_[from];
  piece_.clear();
  for (int o = lo; o <= hi; ++o) piece_.push_back(buf_[f.reversed ? f.hi - 1 - o : f.lo + o]);
  // a prefix or a suffix of the raw order is one end of the stored order
  const int m = hi - lo + 1;
  if ((lo == 0) != f.reversed) f.lo += m;
  else f.hi -= m;
  Segment& t = segs_[to];
  // stored order is raw order, backwards in a reversed segment; the piece goes at the stored
  // back for a raw tail of an unreversed segment or a raw head of a reversed one
  if (t.reversed) std::reverse(piece_.begin(), piece_.end());
  const bool place_back = to_tail != t.reversed;
  const int base = to * stretch_;
  if ((place_back && t.hi + m > base + stretch_) || (!place_back && t.lo - m < base)) recentre(to, place_back ? 0 : m, place_back ? m : 0);
  if (place_back) {
    for (int c : piece_) place_[c] = {to, t.hi}, buf_[t.hi++] = c;
  } else {
    t.lo -= m;
    for (int k = 0; k < m; ++k) place_[piece_[k]] = {to, t.lo + k}, buf_[t.lo + k] = piece_[k];
  }
  if (t.size() > kOversize * segment_size_) oversized_ = true;
}

// moves segment s to the middle of its stretch, leaving room for `front` more nodes before it
// and `back` after
void TwoLevelTour::recentre(int s, int front, int back) {
  ++recentres_;
  Segment& g = segs_[s];
  const int size = g.size(), lo = s * stretch_ + (stretch_ - size - front - back) / 2 + front;
  piece_copy_.assign(buf_.begin() + g.lo, buf_.begin() + g.hi);
  for (int k = 0; k < size; ++k) buf_[lo + k] = piece_copy_[k], place_[piece_copy_[k]].idx = lo + k;
  g.lo = lo, g.hi = lo + size;
}

// the raw ring's run of whole segments first .. last (not all of them) in the opposite order,
// each reversed, in the same rank slots
void TwoLevelTour::reverse_segments(int first, int last) {
  run_.clear();
  for (int s = first;; s = segs_[s].next) {
    run_.push_back(s);
    if (s == last) break;
  }
  const int before = segs_[first].prev, after = segs_[last].next;
  const int count = segments(), k = static_cast<int>(run_.size()), r0 = segs_[first].rank;
  for (int i = 0; i < k; ++i) {
    Segment& g = segs_[run_[k - 1 - i]];
    g.reversed = !g.reversed;
    g.rank = (r0 + i) % count;
    by_rank_[g.rank] = run_[k - 1 - i];
    g.prev = i == 0 ? before : run_[k - i];
    g.next = i == k - 1 ? after : run_[k - 2 - i];
  }
  segs_[before].next = run_[k - 1];
  segs_[after].prev = run_[0];
}

}  // namespace romie::planner
