#include "planner/src/metaheuristics/local_search.h"

namespace romie::planner {
namespace {

void set(int (&e)[2], int a, int b) { e[0] = a, e[1] = b; }

// removes (a,b) and (c,d) where b, d lie on the same side of a, c; adds (a,c), (b,d)
void make_move(ArrayTour& tour, int a, int b, int c, int d) {
  if (tour.next(a) == b) tour.two_opt_move(a, c);
  else tour.two_opt_move(b, d);
}

// the last node of the forward segment of `len` nodes starting at s1
int segment_end(const ArrayTour& tour, int s1, int len) {
  int s2 = s1;
  for (int k = 1; k < len; ++k) s2 = tour.next(s2);
  return s2;
}

}  // namespace

MoveEdges move_edges(const ArrayTour& tour, const Move& m) {
  MoveEdges e;
  const int n = tour.size();
  if (n < 5) return e;
  switch (m.kind) {
    case Move::TwoOpt: {
      const int a = m.a, c = m.b, b = tour.next(a), d = tour.next(c);
      if (a == c || b == c || d == a) return e;
      set(e.removed[0], a, b), set(e.removed[1], c, d);
      set(e.added[0], a, c), set(e.added[1], b, d);
      e.count = 2;
      return e;
    }
    case Move::Relocate: {
      if (m.len >= n - 3) return e;
      const int s1 = m.a, s2 = segment_end(tour, s1, m.len);
      const int p = tour.prev(s1), q = tour.next(s2);
      const int c = m.b, d = tour.next(c);
      // the target edge must lie outside the segment and not be (p, s1) or (s2, q)
      for (int x = s1, k = 0; k < m.len; ++k, x = tour.next(x))
        if (x == c || x == d) return e;
      if (c == p || d == q || d == p) return e;
      set(e.removed[0], p, s1), set(e.removed[1], s2, q), set(e.removed[2], c, d);
      set(e.added[0], p, q);
      if (m.straight) set(e.added[1], c, s1), set(e.added[2], s2, d);
      else set(e.added[1], c, s2), set(e.added[2], s1, d);
      e.count = 3;
      return e;
    }
    case Move::Exchange: {
      const int u = m.a, v = m.b;
      if (u == v) return e;
      const int pu = tour.prev(u), nu = tour.next(u), pv = tour.prev(v), nv = tour.next(v);
      if (nu == v) {  // pu u v nv -> pu v u nv
        if (nv == pu) return e;
        set(e.removed[0], pu, u), set(e.removed[1], v, nv);
        set(e.added[0], pu, v), set(e.added[1], u, nv);
        e.count = 2;
      } else if (nv == u) {
        if (nu == pv) return e;
        set(e.removed[0], pv, v), set(e.removed[1], u, nu);
        set(e.added[0], pv, u), set(e.added[1], v, nu);
        e.count = 2;
      } else {
        set(e.removed[0], pu, u), set(e.removed[1], u, nu), set(e.removed[2], pv, v), set(e.removed[3], v, nv);
        set(e.added[0], pu, v), set(e.added[1], v, nu), set(e.added[2], pv, u), set(e.added[3], u, nv);
        e.count = 4;
      }
      return e;
    }
  }
  return e;
}

void apply_move(ArrayTour& tour, const Move& m) {
  switch (m.kind) {
    case Move::TwoOpt:
      tour.two_opt_move(m.a, m.b);
      return;
    case Move::Relocate: {
      const int s1 = m.a, s2 = segment_end(tour, s1, m.len);
      const int p = tour.prev(s1), q = tour.next(s2);
      const int c = m.b, d = tour.next(c);
      if (q == c) {  // p s1..s2 c d: only the segment and c's edge change
        make_move(tour, p, s1, c, d);  // p c s2..s1 d
        if (m.straight && m.len > 1) make_move(tour, c, s2, s1, d);
        return;
      }
      make_move(tour, p, s1, c, d);  // p c .. q s2 .. s1 d
      make_move(tour, p, c, q, s2);  // p q .. c s2 .. s1 d
      if (m.straight && m.len > 1) make_move(tour, c, s2, s1, d);
      return;
    }
    case Move::Exchange:
      tour.swap_nodes(m.a, m.b);
      return;
  }
}

}  // namespace romie::planner
