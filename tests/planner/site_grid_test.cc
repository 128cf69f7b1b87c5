// Sites from a polygon: spacing, containment, holes, keep-outs, orientation, lat/lon, and the
// errors a user meets (too small, not a polygon, bad spacing).
#include "planner/site_grid.h"

#include <cmath>

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "temp_files.h"

namespace romie::planner {
namespace {

using Ring = std::vector<std::array<double, 2>>;

FieldPolygon planar(std::vector<Ring> rings) {
  FieldPolygon p;
  p.kind = CoordinateKind::Planar;
  p.rings = std::move(rings);
  p.where = "field.yaml";
  p.line = 4;
  p.what = "sites.polygon";
  return p;
}

const Ring kSquare100 = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};

double nearest_other(const SiteSet& s, int i) {
  double best = 1e18;
  for (int j = 0; j < s.size(); ++j)
    if (j != i) best = std::min(best, std::hypot(s.a[i] - s.a[j], s.b[i] - s.b[j]));
  return best;
}

TEST(SiteGrid, CellCentresOfTheSpacingInsideTheField) {
  const SiteSet s = grid_sites(planar({kSquare100}), {}, {25, 0});
  ASSERT_EQ(s.size(), 16);  // 4 x 4 cells of 25 m
  EXPECT_FALSE(s.geographic());
  for (int i = 0; i < s.size(); ++i) {
    EXPECT_GT(s.a[i], 0);
    EXPECT_LT(s.a[i], 100);
    EXPECT_GT(s.b[i], 0);
    EXPECT_LT(s.b[i], 100);
    EXPECT_NEAR(nearest_other(s, i), 25, 1e-9);
    EXPECT_NEAR(std::fmod(s.a[i], 25), 12.5, 1e-9);  // cell centres
  }
  EXPECT_EQ(s.id[0], "R1C1");
  EXPECT_EQ(s.id[15], "R4C4");
}

TEST(SiteGrid, OnlySitesInsideANonConvexField) {
  // an L: the square without its top-right quarter
  const Ring l = {{0, 0}, {100, 0}, {100, 50}, {50, 50}, {50, 100}, {0, 100}};
  const SiteSet s = grid_sites(planar({l}), {}, {25, 0});
  EXPECT_EQ(s.size(), 12);
  for (int i = 0; i < s.size(); ++i) EXPECT_FALSE(s.a[i] > 50 && s.b[i] > 50) << s.id[i];
}

TEST(SiteGrid, AHoleAndAKeepOutLeaveTheirCellsOut) {
  const Ring hole = {{30, 30}, {45, 30}, {45, 45}, {30, 45}};  // holds the centre (37.5, 37.5)
  const SiteSet with_hole = grid_sites(planar({kSquare100, hole}), {}, {25, 0});
  EXPECT_EQ(with_hole.size(), 15);
  for (int i = 0; i < with_hole.size(); ++i) EXPECT_FALSE(with_hole.a[i] == 37.5 && with_hole.b[i] == 37.5);
  const FieldPolygon pit = planar({{{55, 55}, {95, 55}, {95, 95}, {55, 95}}});  // holds 4 centres
  const SiteSet both = grid_sites(planar({kSquare100, hole}), {pit}, {25, 0});
  EXPECT_EQ(both.size(), 11);
  for (int i = 0; i < both.size(); ++i) EXPECT_FALSE(both.a[i] > 55 && both.b[i] > 55) << both.id[i];
}

TEST(SiteGrid, RowsFollowTheOrientation) {
  const SiteSet s = grid_sites(planar({{{-200, -200}, {200, -200}, {200, 200}, {-200, 200}}}), {}, {20, 30});
  ASSERT_GT(s.size(), 100);
  // R1C1 to R1C2 is one step along a row: 20 m at 30 degrees from x
  ASSERT_EQ(s.id[0].substr(0, 2), "R1");
  int next = -1;
  for (int i = 0; i < s.size(); ++i)
    if (s.id[i] == s.id[0].substr(0, s.id[0].find('C') + 1) + std::to_string(std::stoi(s.id[0].substr(s.id[0].find('C') + 1)) + 1)) next = i;
  ASSERT_GE(next, 0);
  EXPECT_NEAR(std::atan2(s.b[next] - s.b[0], s.a[next] - s.a[0]) * 180 / M_PI, 30, 1e-9);
  EXPECT_NEAR(std::hypot(s.b[next] - s.b[0], s.a[next] - s.a[0]), 20, 1e-9);
}

TEST(SiteGrid, GeographicFieldsAreGriddedInMetres) {
  // about 300 m x 300 m at the Ity field, as lat/lon
  FieldPolygon f;
  f.kind = CoordinateKind::Geographic;
  f.rings = {{{6.870, -8.100}, {6.870, -8.0973}, {6.8727, -8.0973}, {6.8727, -8.100}}};
  f.where = "field.geojson";
  const SiteSet s = grid_sites(f, {}, {50, 0});
  ASSERT_TRUE(s.geographic());
  ASSERT_GE(s.size(), 25);
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  for (int i = 0; i < s.size(); ++i) {
    double best = 1e18;
    for (int j = 0; j < s.size(); ++j) {
      if (j == i) continue;
      double d = 0;
      g.Inverse(s.a[i], s.b[i], s.a[j], s.b[j], d);
      best = std::min(best, d);
    }
    EXPECT_NEAR(best, 50, 0.05);  // the tangent plane's distortion over 300 m is far below 5 cm
    EXPECT_GT(s.a[i], 6.870);
    EXPECT_LT(s.a[i], 6.8727);
  }
}

TEST(SiteGrid, AFieldTooSmallForOneSiteIsAClearError) {
  try {
    grid_sites(planar({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}), {}, {25, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "field.yaml");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.message().find("too small for one site at 25 m spacing"), std::string::npos) << e.message();
  }
  // one cell's centre inside: a route needs two
  EXPECT_THROW(grid_sites(planar({{{0, 0}, {30, 0}, {30, 30}, {0, 30}}}), {}, {25, 0}), InputError);
}

TEST(SiteGrid, WhatIsNotAPolygonIsRefusedWithItsReason) {
  const auto message = [](const FieldPolygon& f, GridSpec g = {10, 0}) {
    try {
      grid_sites(f, {}, g);
    } catch (const InputError& e) {
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_NE(message(planar({{{0, 0}, {100, 100}, {100, 0}, {0, 100}}})).find("not a valid polygon"), std::string::npos);  // a bow tie
  EXPECT_NE(message(planar({{{0, 0}, {100, 0}}})).find("at least 3"), std::string::npos);
  EXPECT_NE(message(planar({{{0, 0}, {NAN, 0}, {0, 100}}})).find("not finite"), std::string::npos);
  EXPECT_NE(message(planar({kSquare100}), {0, 0}).find("spacing"), std::string::npos);
  EXPECT_NE(message(planar({kSquare100}), {NAN, 0}).find("spacing"), std::string::npos);
  EXPECT_NE(message(planar({{{0, 0}, {1e6, 0}, {1e6, 1e6}, {0, 1e6}}}), {1, 0}).find("over 100000 sites"), std::string::npos);
  // a hole reaching 500 km out of its field (found by fuzz_polygon: Boost's integer rescaling
  // overflowed on it)
  FieldPolygon far = planar({});
  far.kind = CoordinateKind::Geographic;
  far.rings = {{{6.8724886, -8.1068902}, {6.8721269, -8.1042663}, {6.8744783, -8.1039948}, {6.8749304, -8.1066188}},
               {{6.8733026, -8.1058045}, {5.8733026, -8.1052616}, {6.8738452, -3.1052616}, {6.8738452, -8.1058045}}};
  EXPECT_NE(message(far).find("not a valid polygon"), std::string::npos) << message(far);
  FieldPolygon geo = planar({kSquare100});
  geo.kind = CoordinateKind::Geographic;
  EXPECT_NE(message(geo).find("not a latitude"), std::string::npos);
}

TEST(SiteGrid, GeoJsonPolygonsAreReadAsLonLat) {
  testing::TempDir dir;
  const std::string path = dir.write("f.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [-8.1, 6.87]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
      [[-8.100, 6.870], [-8.097, 6.870], [-8.097, 6.873], [-8.100, 6.873], [-8.100, 6.870]],
      [[-8.099, 6.871], [-8.098, 6.871], [-8.098, 6.872], [-8.099, 6.872], [-8.099, 6.871]]]}}]})");
  const std::vector<FieldPolygon> p = load_polygons_geojson(path);
  ASSERT_EQ(p.size(), 1u);  // the point is no field
  ASSERT_EQ(p[0].rings.size(), 2u);
  EXPECT_EQ(p[0].rings[0][1][0], 6.870);  // (lat, lon) from [lon, lat]
  EXPECT_EQ(p[0].rings[0][1][1], -8.097);
  EXPECT_EQ(p[0].what, "features[1].geometry.coordinates");
  const std::string bad = dir.write("bad.geojson", R"({"type": "Polygon", "coordinates": [[[-8.1, 6.87], [-8.0, "x"]]]})");
  try {
    load_polygons_geojson(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coordinates[0][1]: expected a position"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_polygons_geojson(dir.write("none.geojson", R"({"type": "FeatureCollection", "features": []})")), InputError);
  // a type that is not a text (found by fuzz_polygon: it escaped as a JSON type error)
  EXPECT_THROW(load_polygons_geojson(dir.write("typed.geojson", R"({"type": 7})")), InputError);
}

}  // namespace
}  // namespace romie::planner
