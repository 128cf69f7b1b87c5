// The perturbations of iterated LK: which four tour edges to cut, and how to reconnect the three
// segments between them. Positions p[0] < p[1] < p[2] < p[3] cut the edges after them, so the
// tour reads R S0 S1 S2 with S0 = p[0]+1 .. p[1], S1 = .. p[2], S2 = .. p[3]. Tour: ArrayTour or
// TwoLevelTour (whose positions, read in O(sqrt n), count from its first segment).
#pragma once

#include <random>
#include <vector>

#include "planner/problem.h"
#include "planner/src/tours/array_tour.h"
#include "planner/src/tours/two_level_tour.h"

namespace romie::planner {

// R S0 S1 S2 becomes R followed by the segments in `order`, each reversed where `reversed` says
// (indexed by segment)
struct Arrangement {
  int order[3];
  bool reversed[3];
};

// the double bridge R S2 S1 S0: four new edges that no sequential 3-opt step undoes
constexpr Arrangement kDoubleBridge = {{2, 1, 0}, {false, false, false}};

// the arrangements (of 3! orders times 2^3 orientations) in which none of the four cut edges
// survives: 25, the double bridge among them
std::vector<Arrangement> arrangements_replacing_every_cut();

// the change in tour cost that arrangement `a` of the segments cut after positions p makes
template <class Tour>
double arrangement_delta(const Problem& problem, const Tour& tour, const int p[4], const Arrangement& a);

// whether one of the edges cut after positions p is the tied edge
template <class Tour>
bool cuts_tied_edge(const Problem& problem, const Tour& tour, const int p[4]);
// whether positions p make a double bridge: four distinct cuts, none at the tied edge
template <class Tour>
bool usable_cuts(const Problem& problem, const Tour& tour, const int p[4]);

// applies arrangement `a` with at most six journaled reversals
template <class Tour>
void arrange(Tour& tour, const int p[4], const Arrangement& a);

// the eight nodes at the ends of the cut edges
template <class Tour>
void cut_ends(const Tour& tour, const int p[4], int ends[8]);

// cut points near one another in space: a random node and short random walks over the candidates
template <class Tour>
void spatial_cuts(const Tour& tour, const std::vector<std::vector<int>>& candidates, std::mt19937_64& rng,
                  int p[4]);

// the lists spatial_cuts walks: `candidates`, less an open route's dummy up to
// kDummyFreeWalkMaxSites sites. The dummy is everyone's candidate and has no place, so a walk
// through it jumps across the field, and LK pays more to repair the kick it makes. Where open
// routes have three fifths of the kicks such jumps were wasted (ity_1000 open, seeds 1-40: the
// same mean gap in 8 % less time; u500-u1000, c1000, k800 open: 0.027 -> 0.020 %); with the
// whole budget, at 2000 sites, they pay as moves of the free end (0.080 -> 0.092 % without)
std::vector<std::vector<int>> walk_lists(const Problem& problem, const std::vector<std::vector<int>>& candidates);
constexpr int kDummyFreeWalkMaxSites = 1000;

// cut points near one another in the tour: segments of at most 50 nodes (n >= 8)
void segment_cuts(int n, std::mt19937_64& rng, int p[4]);

// `count` double bridges one after another, each at four cut points drawn anywhere on the tour
// (never at the tied edge), whatever they cost; `ends` gets the cut edges' end nodes, where LK
// should repair. Far-reaching where the kicks above are local: it gives each racing trial of
// iterated LK its own start, away from the basin the shared local optimum sits in
template <class Tour>
void scatter_double_bridges(const Problem& problem, Tour& tour, std::mt19937_64& rng, int count,
                            std::vector<int>* ends);

// Cuts four of the tour's longest edges and applies the cheapest arrangement over 4 random draws.
// Between clusters these edges are the links, so this kick reorders whole clusters and moves the
// free end across the field, which the two kinds above (within about 50 tour positions) cannot.
// The pool is the 12 longest edges (on an open route the free end is always among them), unless
// more than 12 edges are links, longer than kLinkSpacings times the local spacing (`scale`) at
// both ends: then the pool is that many of the longest (at most kMaxLinkPool), and each draw cuts
// one of them and three of the kNearbyLinks nearest to it, since a wrong cluster order is fixed
// among neighbouring clusters. On the Ity sets and uniform fields no edge is a link, so the pool
// stays 12. Returns false, changing nothing, when no draw avoids the tied edge; else the cut ends
// and the change in cost.
constexpr int kLongEdgePool = 12;
constexpr double kLinkSpacings = 3.0;
constexpr int kMaxLinkPool = 48;
constexpr int kNearbyLinks = 6;
template <class Tour>
bool long_edge_kick(const Problem& problem, Tour& tour, std::mt19937_64& rng,
                    const std::vector<Arrangement>& arrangements, const std::vector<double>& scale, int ends[8],
                    double* delta);

// each node's local spacing for long_edge_kick: its third-cheapest candidate edge to another site
// (infinite for the dummy and for nodes with fewer than three)
std::vector<double> local_scales(const Problem& problem, const std::vector<std::vector<int>>& candidates);

}  // namespace romie::planner
