// Sites from a field's boundary: the study's grid-based site selection. A polygon (with holes),
// minus keep-out polygons, is covered by a square grid of a given spacing and orientation, and a
// site stands at the centre of every grid cell whose centre lies inside the field. The sites come
// out as a SiteSet in the polygon's own coordinates, so everything after sees a site file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "planner/sites.h"

namespace romie::planner {

struct FieldPolygon {
  CoordinateKind kind = CoordinateKind::Geographic;
  // rings[0] the boundary, the rest holes; each vertex (lat, lon) in degrees or (x, y) in metres,
  // closed or not
  std::vector<std::vector<std::array<double, 2>>> rings;
  std::string where;  // the file (or scenario file) it came from, for messages
  int line = 0;       // its line there (0: a JSON file, `what` says where)
  std::string what;   // "features[2]" or "sites.polygon": which polygon of that file
};

struct GridSpec {
  double spacing_m = 0;        // between neighbouring sites, along and across the rows
  double orientation_deg = 0;  // the rows' direction, counter-clockwise from east (x)
};

// The grid's sites inside `field` and outside every keep-out, row by row, with ids R<row>C<col>
// (1-based). Geographic polygons are gridded in the local tangent plane at the field's first
// vertex (GeographicLib) and the sites returned as lat/lon. Throws InputError naming the polygon
// when one is not a valid polygon (too few vertices, self-intersecting, not finite, lat/lon out of
// range), when keep-outs and field differ in kind, when the spacing is not positive or would give
// over 100,000 sites, and when fewer than 2 sites fit ("too small for one site at 25 m spacing").
SiteSet grid_sites(const FieldPolygon& field, const std::vector<FieldPolygon>& keep_outs, const GridSpec& grid);

// Every Polygon in a GeoJSON file (RFC 7946: [lon, lat] positions): a bare Polygon, a Feature,
// or a FeatureCollection's Polygon features (MultiPolygons give one each). Throws InputError
// naming the file and the JSON member of the first problem, or when it holds no polygon.
std::vector<FieldPolygon> load_polygons_geojson(const std::string& path);

}  // namespace romie::planner
