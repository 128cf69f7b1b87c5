#include "sim/mission/src/site_grid_file.h"

#include <cmath>

#include "common/file_digest.h"
#include "common/input_error.h"
#include "planner/site_grid.h"

namespace romie::sim {

namespace {

using planner::FieldPolygon;

// [[a, b], ...]: a ring of vertices written inline
std::vector<std::array<double, 2>> ring_of(const yaml::Document& doc, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() < 3) yaml::fail(doc, node, key, "expected a list of at least 3 vertices [a, b]");
  std::vector<std::array<double, 2>> ring;
  for (const YAML::Node& v : node) {
    if (!v.IsSequence() || v.size() != 2 || !v[0].IsScalar() || !v[1].IsScalar()) yaml::fail(doc, v, key, "expected a vertex [a, b]");
    std::array<double, 2> p{};
    for (int k = 0; k < 2; ++k) {
      try {
        p[k] = v[k].as<double>();
      } catch (const YAML::Exception&) {
        yaml::fail(doc, v[k], key, "expected a number, got '" + excerpt(v[k].Scalar()) + "'");
      }
      if (!std::isfinite(p[k])) yaml::fail(doc, v[k], key, "is not finite");
    }
    ring.push_back(p);
  }
  return ring;
}

// `{lat_lon: [...], holes: [[...]]}` or `{xy: [...], holes: [...]}`
FieldPolygon inline_polygon(const yaml::Document& doc, const YAML::Node& node, const std::string& key) {
  yaml::reject_unknown_keys(doc, node, {"lat_lon", "xy", "holes"}, key);
  const bool ll = node["lat_lon"].IsDefined(), xy = node["xy"].IsDefined();
  if (ll == xy) yaml::fail(doc, node, key, "expected its vertices as lat_lon: [[lat, lon], ...] or as xy: [[x, y], ...] (one of them)");
  FieldPolygon p;
  p.kind = ll ? planner::CoordinateKind::Geographic : planner::CoordinateKind::Planar;
  p.where = doc.path;
  p.line = yaml::line_of(node);
  p.what = key;
  p.rings.push_back(ring_of(doc, node[ll ? "lat_lon" : "xy"], key + (ll ? ".lat_lon" : ".xy")));
  const YAML::Node holes = node["holes"];
  if (holes.IsDefined()) {
    if (!holes.IsSequence()) yaml::fail(doc, holes, key + ".holes", "expected a list of rings");
    for (const YAML::Node& h : holes) p.rings.push_back(ring_of(doc, h, key + ".holes"));
  }
  return p;
}

// a polygon as a scenario writes it: a GeoJSON file's name, or inline; `only_one`: the file must
// hold exactly one (the field), else every polygon it holds (keep-outs)
std::vector<FieldPolygon> polygons_at(const yaml::Document& doc, const YAML::Node& node, const std::string& key, bool only_one, Scenario* s,
                                      const std::string& role) {
  if (node.IsMap()) return {inline_polygon(doc, node, key)};
  if (!node.IsScalar() || node.Scalar().empty()) yaml::fail(doc, node, key, "expected a GeoJSON file or {lat_lon: [...]} or {xy: [...]}");
  const std::string given = node.Scalar(), resolved = yaml::resolve_path(doc, given);
  std::vector<FieldPolygon> found;
  try {
    found = planner::load_polygons_geojson(resolved);
  } catch (const InputError& e) {
    if (e.where() != resolved || e.line() > 0 || e.message().rfind("cannot", 0) != 0) throw;
    yaml::fail(doc, node, key, given + ": " + e.message());
  }
  if (only_one && found.size() != 1)
    yaml::fail(doc, node, key, given + " holds " + std::to_string(found.size()) + " polygons; the field is one (give the others as keep_out)");
  s->inputs.push_back({role, given, resolved, sha256_of_file(resolved)});
  return found;
}

}  // namespace

planner::SiteSet read_site_grid(const yaml::Document& doc, const YAML::Node& node, Scenario* s, std::string* where) {
  yaml::reject_unknown_keys(doc, node, {"polygon", "spacing_m", "orientation_deg", "keep_out"}, "sites");
  const YAML::Node poly = yaml::child(doc, node, "sites.polygon", true);
  const FieldPolygon field = polygons_at(doc, poly, "sites.polygon", true, s, "sites_polygon")[0];
  planner::GridSpec grid;
  grid.spacing_m = yaml::number(doc, node, "sites.spacing_m", 0, 0.5, 1e5, true);
  grid.orientation_deg = yaml::number(doc, node, "sites.orientation_deg", 0, -360, 360);
  std::vector<FieldPolygon> keep_outs;
  const YAML::Node outs = yaml::child(doc, node, "sites.keep_out", false);
  if (outs.IsDefined()) {
    if (!outs.IsSequence()) yaml::fail(doc, outs, "sites.keep_out", "expected a list of polygons (GeoJSON files or inline)");
    for (const YAML::Node& k : outs)
      for (FieldPolygon& p : polygons_at(doc, k, "sites.keep_out", false, s, "sites_keep_out")) keep_outs.push_back(p);
  }
  *where = field.where;
  return planner::grid_sites(field, keep_outs, grid);
}

}  // namespace romie::sim
