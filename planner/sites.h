// Sampling sites as read from a file: geographic (lat/lon degrees) or planar (x/y metres).
#pragma once

#include <algorithm>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace romie::planner {

enum class CoordinateKind { Geographic, Planar };

struct SiteSet {
  std::string source;                 // file name, used in messages
  CoordinateKind kind = CoordinateKind::Geographic;
  std::vector<double> a;              // latitude (deg) or x (m)
  std::vector<double> b;              // longitude (deg) or y (m)
  std::vector<int> line;              // 1-based source line of each site (0 when unknown)
  std::vector<std::string> id, name;  // each site's own id and name from the file ("" when it has none)
  std::vector<std::pair<int, int>> duplicates;  // (earlier, later) sites at the same position

  int size() const { return static_cast<int>(a.size()); }
  bool geographic() const { return kind == CoordinateKind::Geographic; }
  // how messages and reports name site i: its id when it has one, else its 0-based index
  std::string label(int i) const { return !id.empty() && !id[i].empty() ? id[i] : std::to_string(i); }
  bool has_ids() const { return std::any_of(id.begin(), id.end(), [](const std::string& s) { return !s.empty(); }); }
  bool has_names() const { return std::any_of(name.begin(), name.end(), [](const std::string& s) { return !s.empty(); }); }
};

// Reads a CSV (header lat,lon or x,y, optional id and name columns; other columns ignored) or a
// GeoJSON FeatureCollection of Points (a feature's `id`, or properties `id` and `name`), chosen
// by extension (.json/.geojson) or by a leading '{'. Throws InputError naming the file and line
// (or JSON field) of the first problem; requires at least 2 sites, ids unique and names and ids
// valid UTF-8.
SiteSet load_sites(const std::string& path);

// The same parsers on in-memory text; `name` is used in messages.
SiteSet parse_sites_csv(std::istream& in, const std::string& name);
SiteSet parse_sites_geojson(const std::string& text, const std::string& name);

}  // namespace romie::planner
