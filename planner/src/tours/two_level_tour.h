// A closed tour as a two-level doubly-linked list (Fredman, Johnson, McGeoch & Ostheimer 1995):
// the tour is cut into segments of about 2 sqrt(n) nodes, each an array with a reversed bit,
// held in a ring. A reversal splits at most the two segments at its ends, moving the smaller
// piece into the neighbouring segment, then reverses the order of the whole segments between:
// O(sqrt n) where an array's costs O(n). The same interface as ArrayTour for iterated LK:
// next/prev, between, 2-opt moves and exact run reversals with a journal; pos() and at() count
// from the first segment in O(sqrt n), for the kicks' few reads. Used above 3000 sites: on a
// 10 000-site corridor, whose out-and-back tour made array reversals 55-60 % of the run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace romie::planner {

class TwoLevelTour {
 public:
  // segment_size <= 0: about sqrt(n)
  explicit TwoLevelTour(const std::vector<int>& tour, int segment_size = 0);

  int size() const { return n_; }
  int next(int c) const {
    const Segment& s = segs_[place_[c].seg];
    const int i = place_[c].idx;
    if (s.reversed == reversed_) {
      if (i + 1 < s.hi) return buf_[i + 1];
    } else if (i > s.lo) {
      return buf_[i - 1];
    }
    const Segment& t = segs_[reversed_ ? s.prev : s.next];
    return t.reversed == reversed_ ? buf_[t.lo] : buf_[t.hi - 1];
  }
  int prev(int c) const {
    const Segment& s = segs_[place_[c].seg];
    const int i = place_[c].idx;
    if (s.reversed == reversed_) {
      if (i > s.lo) return buf_[i - 1];
    } else if (i + 1 < s.hi) {
      return buf_[i + 1];
    }
    const Segment& t = segs_[reversed_ ? s.next : s.prev];
    return t.reversed == reversed_ ? buf_[t.hi - 1] : buf_[t.lo];
  }
  // whether b lies on the forward path from a to c, both ends included
  bool between(int a, int b, int c) const {
    if (reversed_) std::swap(a, c);
    const std::int64_t ka = key(a), kb = key(b), kc = key(c);
    return ka <= kc ? ka <= kb && kb <= kc : kb >= ka || kb <= kc;
  }
  // steps forward from at(0) to c, and the node that many steps on: O(segments)
  int pos(int c) const;
  int at(int p) const;
  // the tour from at(0)
  std::vector<int> nodes() const;

  // replace edges (a, next a) and (c, next c) with (a, c) and (next a, next c)
  void two_opt_move(int a, int c) { reverse_run(next(a), c); }
  // reverse the forward run of nodes from `first` to `last`, exactly that run
  void reverse_run(int first, int last);

  // as ArrayTour's: undo every change since clear_journal(), or those after a mark
  void clear_journal() { journal_.clear(); }
  void undo_journal() { undo_to(0); }
  size_t mark() const { return journal_.size(); }
  void undo_to(size_t mark);

  int segments() const { return static_cast<int>(segs_.size()); }
  // times a drifted segment made it rebuild its segments
  int rebuilds() const { return rebuilds_; }
  // times a segment ran out of room at one end of its stretch and was moved to the middle
  int recentres() const { return recentres_; }

 private:
  // a run of the tour: buf_[lo .. hi-1], read backwards when `reversed`, inside the segment's
  // own stretch of buf_ (room to grow at both ends). Below, "raw" order is the tour read with
  // the whole-tour flag reversed_ ignored
  struct Segment {
    int lo = 0, hi = 0;
    bool reversed = false;
    int rank = 0;  // place in the raw ring, 0 .. segments-1
    int next = 0, prev = 0;
    int size() const { return hi - lo; }
  };

  // c's place in raw order: segment rank, then offset from the segment's raw head
  std::int64_t key(int c) const { return (std::int64_t{segs_[place_[c].seg].rank} << 32) | offset(c); }
  int offset(int c) const {
    const Segment& s = segs_[place_[c].seg];
    return s.reversed ? s.hi - 1 - place_[c].idx : place_[c].idx - s.lo;
  }
  int raw_head(int s) const { return segs_[s].reversed ? buf_[segs_[s].hi - 1] : buf_[segs_[s].lo]; }
  int raw_tail(int s) const { return segs_[s].reversed ? buf_[segs_[s].lo] : buf_[segs_[s].hi - 1]; }
  int raw_next(int c) const {
    const Segment& s = segs_[place_[c].seg];
    const int i = place_[c].idx;
    if (!s.reversed) return i + 1 < s.hi ? buf_[i + 1] : raw_head(s.next);
    return i > s.lo ? buf_[i - 1] : raw_head(s.next);
  }
  int raw_prev(int c) const {
    const Segment& s = segs_[place_[c].seg];
    const int i = place_[c].idx;
    if (!s.reversed) return i > s.lo ? buf_[i - 1] : raw_tail(s.prev);
    return i + 1 < s.hi ? buf_[i + 1] : raw_tail(s.prev);
  }
  // segments the raw run a..b touches beyond its first: 0 inside one segment, all when it wraps
  int span(int a, int b) const {
    const int count = segments();
    if (place_[a].seg == place_[b].seg) return offset(a) <= offset(b) ? 0 : count;
    return (segs_[place_[b].seg].rank - segs_[place_[a].seg].rank + count) % count;
  }

  // reverses the run from first to last exactly, without journaling
  void flip(int first, int last);
  void raw_reverse(int a, int b);
  void reverse_inside(int s, int a, int b);
  void split_before(int a);
  void split_after(int b, int keep_head_of);
  void reverse_segments(int first, int last);
  // moves the raw offsets [lo, hi] of segment `from` (a prefix or a suffix) to the raw tail
  // (to_tail) or head of segment `to`
  void move_piece(int from, int lo, int hi, int to, bool to_tail);
  void recentre(int s, int front, int back);
  void build(const std::vector<int>& tour);

  int n_ = 0;
  int segment_size_ = 0;
  bool reversed_ = false;  // the whole tour is read backwards
  bool oversized_ = false;  // a segment has outgrown the limit: rebuilt after the reversal
  int rebuilds_ = 0, recentres_ = 0;
  struct Place {
    int seg, idx;  // a node's segment and its place in buf_: read together
  };
  std::vector<Place> place_;
  std::vector<int> buf_;
  int stretch_ = 0;  // room in buf_ per segment
  std::vector<Segment> segs_;
  std::vector<int> by_rank_;
  std::vector<int> piece_, piece_copy_, run_;  // scratch
  std::vector<std::pair<int, int>> journal_;  // runs reversed, as (first, last)
};

}  // namespace romie::planner
