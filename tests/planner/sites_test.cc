#include "planner/sites.h"

#include <sstream>

#include <gtest/gtest.h>

#include "planner/input_error.h"

namespace romie::planner {
namespace {

SiteSet csv(const std::string& text) {
  std::istringstream in(text);
  return parse_sites_csv(in, "t.csv");
}

TEST(SitesCsv, ReadsLatLon) {
  const SiteSet s = csv("lat,lon\n6.88,-8.10\n6.87,-8.09\n");
  ASSERT_EQ(s.size(), 2);
  EXPECT_TRUE(s.geographic());
  EXPECT_DOUBLE_EQ(s.a[1], 6.87);
  EXPECT_DOUBLE_EQ(s.b[1], -8.09);
  EXPECT_EQ(s.line[1], 3);
}

}  // namespace
}  // namespace romie::planner
