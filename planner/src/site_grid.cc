#include "planner/site_grid.h"

#include <cmath>
#include <cstdio>

#include <GeographicLib/LocalCartesian.hpp>
// without it, Boost 1.74 rescales coordinates to integers for robustness and overflows them on
// far-apart vertices (UBSan, found by fuzz_polygon); later Boost versions made this the default
#define BOOST_GEOMETRY_NO_ROBUSTNESS
// Boost 1.74's geometry includes a header of its own it has deprecated; the note it prints on
// every build is Boost's business, not ours
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::planner {

namespace bg = boost::geometry;

namespace {

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>;

constexpr double kPi = 3.14159265358979323846;
constexpr long kMaxSites = 100000;
constexpr std::size_t kMaxVertices = 10000;  // per polygon
constexpr double kMaxWork = 5e8;             // grid cells x vertices tested: a second or two

[[noreturn]] void fail(const FieldPolygon& p, const std::string& message) {
  throw InputError(p.where, p.line, (p.what.empty() ? "" : p.what + ": ") + message);
}

// a polygon's rings in the grid's frame: projected to metres (geographic), then turned by
// -orientation so the rows run along u
class GridFrame {
 public:
  GridFrame(const FieldPolygon& field, double orientation_deg)
      : geographic_(field.kind == CoordinateKind::Geographic),
        cos_(std::cos(orientation_deg * kPi / 180)),
        sin_(std::sin(orientation_deg * kPi / 180)) {
    if (geographic_) proj_.Reset(field.rings[0][0][0], field.rings[0][0][1], 0);
  }

  Point to_grid(const std::array<double, 2>& v) const {
    double x = v[0], y = v[1], z = 0;
    if (geographic_) proj_.Forward(v[0], v[1], 0, x, y, z);
    return {cos_ * x + sin_ * y, -sin_ * x + cos_ * y};
  }

  std::array<double, 2> from_grid(double u, double w) const {
    const double x = cos_ * u - sin_ * w, y = sin_ * u + cos_ * w;
    if (!geographic_) return {x, y};
    double lat = 0, lon = 0, h = 0;
    proj_.Reverse(x, y, 0, lat, lon, h);
    return {lat, lon};
  }

  Polygon polygon(const FieldPolygon& p) const {
    Polygon poly;
    for (std::size_t r = 0; r < p.rings.size(); ++r) {
      auto& ring = r == 0 ? poly.outer() : (poly.inners().emplace_back(), poly.inners().back());
      for (const auto& v : p.rings[r]) bg::append(ring, to_grid(v));
    }
    bg::correct(poly);  // closes the rings and orients them as Boost.Geometry expects
    std::string why;
    if (!bg::is_valid(poly, why)) fail(p, "not a valid polygon: " + why);
    return poly;
  }

 private:
  bool geographic_;
  double cos_, sin_;
  GeographicLib::LocalCartesian proj_;
};

void check_vertices(const FieldPolygon& p) {
  if (p.rings.empty()) fail(p, "has no boundary");
  std::size_t total = 0;
  for (const auto& ring : p.rings) total += ring.size();
  if (total > kMaxVertices) fail(p, "has " + std::to_string(total) + " vertices; at most " + std::to_string(kMaxVertices) + " (simplify it)");
  for (std::size_t r = 0; r < p.rings.size(); ++r) {
    const std::string ring = r == 0 ? "its boundary" : "hole " + std::to_string(r);
    if (p.rings[r].size() < 3) fail(p, ring + " has " + std::to_string(p.rings[r].size()) + " vertices; a polygon needs at least 3");
    for (std::size_t k = 0; k < p.rings[r].size(); ++k) {
      const auto& v = p.rings[r][k];
      const std::string at = ring + ", vertex " + std::to_string(k);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1])) fail(p, at + " is not finite");
      if (p.kind == CoordinateKind::Geographic && (std::abs(v[0]) > 90 || std::abs(v[1]) > 180))
        fail(p, at + " is not a latitude in [-90, 90] and a longitude in [-180, 180]");
      if (p.kind == CoordinateKind::Planar && (std::abs(v[0]) > 1e7 || std::abs(v[1]) > 1e7)) fail(p, at + " is over 10,000 km from the origin");
    }
  }
}

std::vector<const FieldPolygon*> polygons_of(const FieldPolygon& field, const std::vector<FieldPolygon>& keep_outs) {
  std::vector<const FieldPolygon*> all = {&field};
  for (const FieldPolygon& k : keep_outs) all.push_back(&k);
  return all;
}

std::string metres(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

SiteSet grid_sites(const FieldPolygon& field, const std::vector<FieldPolygon>& keep_outs, const GridSpec& grid) {
  if (!std::isfinite(grid.spacing_m) || grid.spacing_m < 0.5 || grid.spacing_m > 1e5)
    fail(field, "grid spacing " + metres(grid.spacing_m) + " m: expected 0.5 to 100000 m");
  if (!std::isfinite(grid.orientation_deg) || std::abs(grid.orientation_deg) > 360)
    fail(field, "grid orientation " + metres(grid.orientation_deg) + " deg: expected -360 to 360");
  check_vertices(field);
  for (const FieldPolygon& k : keep_outs) {
    check_vertices(k);
    if (k.kind != field.kind) fail(k, "a keep-out must be in the field's coordinates (both lat/lon or both x/y)");
  }
  const GridFrame frame(field, grid.orientation_deg);
  const Polygon area = frame.polygon(field);
  std::vector<Polygon> outs;
  for (const FieldPolygon& k : keep_outs) outs.push_back(frame.polygon(k));

  bg::model::box<Point> box;
  bg::envelope(area, box);
  const double s = grid.spacing_m, u0 = box.min_corner().x(), w0 = box.min_corner().y();
  const double cols = std::floor((box.max_corner().x() - u0) / s) + 1, rows = std::floor((box.max_corner().y() - w0) / s) + 1;
  if (cols * rows > 4.0 * kMaxSites) fail(field, "grid spacing " + metres(s) + " m gives over " + std::to_string(kMaxSites) + " sites; take a wider one");
  double vertices = 0;
  for (const FieldPolygon* p : polygons_of(field, keep_outs))
    for (const auto& ring : p->rings) vertices += static_cast<double>(ring.size());
  if (cols * rows * vertices > kMaxWork)
    fail(field, "grid spacing " + metres(s) + " m over " + metres(vertices) + " polygon vertices is too much work; widen the spacing or simplify the polygons");

  SiteSet out;
  out.source = field.where;
  out.kind = field.kind;
  for (long j = 0; j < static_cast<long>(rows); ++j)
    for (long i = 0; i < static_cast<long>(cols); ++i) {
      // the cell's centre: cells of the spacing from the box's corner
      const Point c(u0 + (i + 0.5) * s, w0 + (j + 0.5) * s);
      if (!bg::within(c, area)) continue;
      bool kept_out = false;
      for (const Polygon& k : outs) kept_out = kept_out || bg::covered_by(c, k);
      if (kept_out) continue;
      const std::array<double, 2> p = frame.from_grid(c.x(), c.y());
      out.a.push_back(p[0]);
      out.b.push_back(p[1]);
      out.line.push_back(0);
      out.id.push_back("R" + std::to_string(j + 1) + "C" + std::to_string(i + 1));
      out.name.emplace_back();
      if (out.size() > kMaxSites) fail(field, "grid spacing " + metres(s) + " m gives over " + std::to_string(kMaxSites) + " sites; take a wider one");
    }
  if (out.size() < 2)
    fail(field, "too small for " + std::string(out.size() == 0 ? "one site" : "a second site") + " at " + metres(s) + " m spacing (area " +
                    metres(std::round(bg::area(area))) + " m^2; a route needs at least 2 sites)");
  return out;
}

namespace {

// [[lon, lat], ...] -> (lat, lon) vertices; `at` names the member for messages
std::vector<std::array<double, 2>> ring_of(const nlohmann::json& j, const std::string& file, const std::string& at) {
  if (!j.is_array()) throw InputError(file, 0, at + ": expected an array of [lon, lat] positions");
  std::vector<std::array<double, 2>> ring;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const nlohmann::json& p = j[k];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(file, 0, at + "[" + std::to_string(k) + "]: expected a position [lon, lat]");
    ring.push_back({p[1].get<double>(), p[0].get<double>()});
  }
  return ring;
}

void add_polygon(const nlohmann::json& coords, const std::string& file, const std::string& at, std::vector<FieldPolygon>* out) {
  if (!coords.is_array() || coords.empty()) throw InputError(file, 0, at + ": expected an array of rings");
  FieldPolygon p;
  p.where = file;
  p.what = at;
  for (std::size_t r = 0; r < coords.size(); ++r) p.rings.push_back(ring_of(coords[r], file, at + "[" + std::to_string(r) + "]"));
  out->push_back(p);
}

void add_geometry(const nlohmann::json& g, const std::string& file, const std::string& at, std::vector<FieldPolygon>* out) {
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string()) throw InputError(file, 0, at + ": expected a geometry with a type");
  const std::string type = g["type"].get<std::string>();
  if (type != "Polygon" && type != "MultiPolygon") return;  // points and lines are not fields
  if (!g.contains("coordinates")) throw InputError(file, 0, at + ".coordinates: missing");
  const nlohmann::json& c = g["coordinates"];
  if (type == "Polygon") return add_polygon(c, file, at + ".coordinates", out);
  if (!c.is_array()) throw InputError(file, 0, at + ".coordinates: expected an array of polygons");
  for (std::size_t k = 0; k < c.size(); ++k) add_polygon(c[k], file, at + ".coordinates[" + std::to_string(k) + "]", out);
}

}  // namespace

std::vector<FieldPolygon> load_polygons_geojson(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, 0, "not a GeoJSON object");
  std::vector<FieldPolygon> out;
  const std::string type = j.contains("type") && j["type"].is_string() ? j["type"].get<std::string>() : "";
  if (type == "FeatureCollection") {
    if (!j.contains("features") || !j["features"].is_array()) throw InputError(path, 0, "features: expected an array");
    for (std::size_t k = 0; k < j["features"].size(); ++k) {
      const nlohmann::json& f = j["features"][k];
      const std::string at = "features[" + std::to_string(k) + "]";
      if (!f.is_object() || !f.contains("geometry")) throw InputError(path, 0, at + ": expected a Feature with a geometry");
      if (!f["geometry"].is_null()) add_geometry(f["geometry"], path, at + ".geometry", &out);
    }
  } else if (type == "Feature") {
    if (!j.contains("geometry") || j["geometry"].is_null()) throw InputError(path, 0, "geometry: missing");
    add_geometry(j["geometry"], path, "geometry", &out);
  } else {
    add_geometry(j, path, "(the geometry)", &out);
  }
  if (out.empty()) throw InputError(path, 0, "holds no Polygon (a field boundary is a GeoJSON Polygon, [lon, lat] positions)");
  return out;
}

}  // namespace romie::planner
