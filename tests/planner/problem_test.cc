#include "planner/problem.h"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

TEST(Problem, OpenAddsADummyTiedToTheStart) {
  const SiteSet s = testing::random_planar(6, 1);
  ProblemSpec spec;
  spec.objective = Objective::Open;
  spec.start = 2;
  const Problem p(s, spec);
  EXPECT_EQ(p.sites(), 6);
  EXPECT_EQ(p.size(), 7);
  EXPECT_TRUE(p.is_fixed(2, 6));
  EXPECT_EQ(p.cost(6, 4), 0.0);
  EXPECT_LT(p.cost(2, 6), -1000.0);
}

TEST(Problem, OrderFromTourStartsAtStartAndEndsAtTiedPartner) {
  const SiteSet s = testing::random_planar(5, 2);
  ProblemSpec spec;
  spec.objective = Objective::Path;
  spec.start = 1;
  spec.end = 3;
  const Problem p(s, spec);
  // tour 0 3 1 4 2 holds edge 3-1; from 1 walk away from 3
  EXPECT_EQ(p.order_from_tour({0, 3, 1, 4, 2}), (std::vector<int>{1, 4, 2, 0, 3}));
  EXPECT_TRUE(is_valid_tour(p, {0, 3, 1, 4, 2}));
  EXPECT_FALSE(is_valid_tour(p, {0, 1, 4, 3, 2}));  // 1 and 3 apart: the tied edge is missing
  EXPECT_FALSE(is_valid_tour(p, {0, 1, 1, 3, 2}));  // not a permutation
}

TEST(Problem, GeodesicLengthIsGeographicLibs) {
  SiteSet s;
  s.source = "two";
  s.a = {6.88, 6.86};
  s.b = {-8.10, -8.12};
  s.line = {2, 3};
  const Problem p(s, ProblemSpec{});
  double d = 0;
  GeographicLib::Geodesic::WGS84().Inverse(6.88, -8.10, 6.86, -8.12, d);
  EXPECT_NEAR(p.route_length({0, 1}), 2 * d, 1e-6);
  // the optimisation cost is the chord: shorter, by far less than a millimetre here
  EXPECT_LT(p.distance(0, 1), d);
  EXPECT_NEAR(p.distance(0, 1), d, 1e-3);
}

TEST(Problem, Deg1e5IsEuclideanOnScaledDegrees) {
  SiteSet s;
  s.source = "two";
  s.a = {6.0, 6.003};
  s.b = {-8.0, -8.004};
  s.line = {2, 3};
  ProblemSpec spec;
  spec.metric = Metric::Deg1e5;
  spec.objective = Objective::Open;
  EXPECT_NEAR(Problem(s, spec).route_length({0, 1}), 500.0, 1e-6);
}

std::string spec_error(const SiteSet& s, const ProblemSpec& spec) {
  try {
    Problem p(s, spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Problem, BadSpecsNameTheOption) {
  const SiteSet s = testing::random_planar(4, 3);
  ProblemSpec spec;
  spec.start = 4;
  EXPECT_EQ(spec_error(s, spec), "start: site 4 is out of range 0..3");
  spec.start = 0;
  spec.objective = Objective::Path;
  EXPECT_EQ(spec_error(s, spec), "end: objective path needs an end site in 0..3");
  spec.end = 0;
  EXPECT_EQ(spec_error(s, spec), "end: end equals start; use the closed objective");
  spec.objective = Objective::Closed;
  spec.end = 2;
  EXPECT_EQ(spec_error(s, spec), "end: an end site needs the objective path");
  spec.end = -1;
  spec.metric = Metric::Deg1e5;
  EXPECT_NE(spec_error(s, spec).find("deg1e5 needs lat,lon sites"), std::string::npos);
  EXPECT_THROW(parse_objective("loop"), InputError);
  EXPECT_THROW(parse_metric("manhattan"), InputError);
}

}  // namespace
}  // namespace romie::planner
