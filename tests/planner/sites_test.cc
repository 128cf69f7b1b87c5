#include "planner/sites.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace romie::planner {
namespace {

SiteSet csv(const std::string& text) {
  std::istringstream in(text);
  return parse_sites_csv(in, "t.csv");
}

// the message of the InputError that parsing `text` raises ("" if none)
std::string csv_error(const std::string& text) {
  try {
    csv(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string geojson_error(const std::string& text) {
  try {
    parse_sites_geojson(text, "t.geojson");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SitesCsv, ReadsLatLonWithLines) {
  const SiteSet s = csv("lat,lon\n6.88,-8.10\n\n6.87,-8.09\n");
  ASSERT_EQ(s.size(), 2);
  EXPECT_TRUE(s.geographic());
  EXPECT_DOUBLE_EQ(s.a[1], 6.87);
  EXPECT_DOUBLE_EQ(s.b[1], -8.09);
  EXPECT_EQ(s.line[0], 2);
  EXPECT_EQ(s.line[1], 4);
}

TEST(SitesCsv, ReadsPlanarAndExtraColumnsInAnyOrder) {
  const SiteSet s = csv("name,y,x\r\na,10,1\r\nb,20,2\r\n");
  ASSERT_EQ(s.size(), 2);
  EXPECT_FALSE(s.geographic());
  EXPECT_DOUBLE_EQ(s.a[1], 2);   // x
  EXPECT_DOUBLE_EQ(s.b[1], 20);  // y
}

TEST(SitesCsv, EmptyFileNamesTheFile) {
  EXPECT_EQ(csv_error(""), "t.csv: file is empty: expected a header lat,lon or x,y");
}

TEST(SitesCsv, MissingHeaderNamesLineOne) {
  EXPECT_EQ(csv_error("6.88,-8.10\n6.87,-8.09\n").rfind("t.csv:1: header must name", 0), 0u);
}

TEST(SitesCsv, NonNumericFieldNamesLineAndField) {
  EXPECT_EQ(csv_error("lat,lon\n6.88,-8.10\n6.87,east\n"), "t.csv:3: field 'lon' is not a number: 'east'");
}

TEST(SitesCsv, NanAndInfinityAreRejected) {
  EXPECT_EQ(csv_error("lat,lon\nnan,-8.10\n6.87,-8.09\n"), "t.csv:2: field 'lat' is not finite: 'nan'");
  EXPECT_EQ(csv_error("x,y\n1,2\n3,inf\n"), "t.csv:3: field 'y' is not finite: 'inf'");
}

TEST(SitesCsv, LatitudeOutOfRange) {
  EXPECT_NE(csv_error("lat,lon\n91,-8.10\n6.87,-8.09\n").find("t.csv:2: lat 91"), std::string::npos);
  EXPECT_NE(csv_error("lat,lon\n6,-8.10\n6.87,-181\n").find("t.csv:3: lon -181"), std::string::npos);
}

TEST(SitesCsv, PlanarCoordinatesTooLargeToMeasure) {
  EXPECT_EQ(csv_error("x,y\n0,0\n1e300,5\n"), "t.csv:3: x is outside +-1e8 m");
}

TEST(SitesCsv, EmptyAndShortRows) {
  EXPECT_EQ(csv_error("lat,lon\n6.88,\n6.87,-8.09\n"), "t.csv:2: field 'lon' is empty");
  EXPECT_EQ(csv_error("lat,lon\n6.88\n"), "t.csv:2: expected 2 fields, found 1");
}

TEST(SitesCsv, RowsWiderThanTheHeaderAreRejected) {
  // decimal commas would otherwise read as lat 6, lon 88
  EXPECT_EQ(csv_error("lat,lon\n6,88,-8,10\n6,87,-8,09\n"),
            "t.csv:2: expected 2 fields, found 4 (decimals take a point, not a comma)");
  EXPECT_EQ(csv_error("x,y\n1,2\n3,4,5\n"), "t.csv:3: expected 2 fields, found 3 (decimals take a point, not a comma)");
  // a trailing comma leaves an empty field, which is harmless
  const SiteSet s = csv("x,y\n1,2,\n3,4, \n");
  ASSERT_EQ(s.size(), 2);
  EXPECT_DOUBLE_EQ(s.b[1], 4.0);
}

TEST(SitesCsv, FewerThanTwoSites) {
  EXPECT_EQ(csv_error("lat,lon\n6.88,-8.10\n"), "t.csv:2: needs at least 2 sites, found 1");
  EXPECT_EQ(csv_error("lat,lon\n"), "t.csv:1: needs at least 2 sites, found 0");
}

TEST(SitesCsv, DuplicatesAreKeptAndReported) {
  const SiteSet s = csv("x,y\n0,0\n5,5\n0,0\n");
  EXPECT_EQ(s.size(), 3);
  ASSERT_EQ(s.duplicates.size(), 1u);
  EXPECT_EQ(s.duplicates[0], std::make_pair(0, 2));
}

TEST(SitesGeoJson, ReadsPointsAsLonLat) {
  const SiteSet s = parse_sites_geojson(R"({"type":"FeatureCollection","features":[
    {"type":"Feature","geometry":{"type":"Point","coordinates":[-8.1,6.88]},"properties":{}},
    {"type":"Feature","geometry":{"type":"Point","coordinates":[-8.09,6.87]}}]})", "t.geojson");
  ASSERT_EQ(s.size(), 2);
  EXPECT_DOUBLE_EQ(s.a[0], 6.88);
  EXPECT_DOUBLE_EQ(s.b[0], -8.1);
}

TEST(SitesGeoJson, ErrorsNameLineOrField) {
  EXPECT_EQ(geojson_error("{\n\"type\": \"FeatureCollection\",\n\"features\": [,]\n}").rfind("t.geojson:3: invalid JSON", 0), 0u);
  EXPECT_EQ(geojson_error(R"({"type":"Feature"})"), "t.geojson:1: expected a GeoJSON FeatureCollection with a 'features' array");
  EXPECT_EQ(geojson_error(R"({"type":"FeatureCollection","features":[{"geometry":{"type":"LineString","coordinates":[]}}]})"),
            "t.geojson: features[0].geometry.type: expected \"Point\"");
  EXPECT_EQ(geojson_error(R"({"type":"FeatureCollection","features":[{"geometry":{"type":"Point","coordinates":[-8,95]}},{"geometry":{"type":"Point","coordinates":[-8,5]}}]})"),
            "t.geojson: features[0].geometry.coordinates[1] (lat) 95.000000 is outside [-90, 90]");
}

TEST(SitesFile, MissingFileAndDispatchByContent) {
  try {
    load_sites("/nonexistent/sites.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/sites.csv: cannot open file");
  }
  const std::string path = ::testing::TempDir() + "/sites_as_json.txt";
  std::ofstream(path) << R"({"type":"FeatureCollection","features":[{"geometry":{"type":"Point","coordinates":[1,2]}},{"geometry":{"type":"Point","coordinates":[3,4]}}]})";
  EXPECT_EQ(load_sites(path).size(), 2);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace romie::planner
