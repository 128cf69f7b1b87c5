#include "planner/src/tours/neighbours.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "planner/problem.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

double share(const SiteSet& sites) {
  const Problem p(sites, ProblemSpec{});
  return collinear_share(p, nearest_neighbours(p, 4));
}

TEST(CollinearShare, TellsLineSurveysFromScatteredFields) {
  // stations 20 m apart on lines 60 m apart: the 4 nearest are the line's, except near its ends
  EXPECT_GE(share(testing::grid_lines(9, 20, 20.0, 60.0)), 0.8);
  // slanted, jittered lines with gaps: most sites still have their 4 nearest on their line
  EXPECT_GE(share(testing::survey_lines(9, 60, 25.0, 100.0, 0.2, 3)), 0.5);
  // a square grid has its nearest in two directions, scattered sites in every direction
  EXPECT_EQ(share(testing::grid_lines(15, 15, 50.0, 50.0)), 0.0);
  EXPECT_LT(share(testing::random_planar(500, 2)), 0.05);
  EXPECT_LT(share(testing::corridor(400, 4000.0, 60.0, 8)), 0.15);
}

TEST(QuadrantNeighbours, FindTheDiagonalsOnBothSidesOfAGridLine) {
  // site 50 is station 10 of line 2 (lines along x, 20 m x 60 m): its nearest in every quadrant
  // off the axes are the one-station diagonals to both neighbouring lines
  const SiteSet grid = testing::grid_lines(5, 20, 20.0, 60.0);
  const Problem p(grid, ProblemSpec{});
  const auto lists = quadrant_neighbours(p, 4, 1);
  const auto& l = lists[50];
  for (int diagonal : {29, 31, 69, 71}) EXPECT_NE(std::find(l.begin(), l.end(), diagonal), l.end()) << diagonal;
}

}  // namespace
}  // namespace romie::planner
