#include "planner/sites.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::planner {
namespace {

constexpr double kMaxPlanar = 1e8;  // metres

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  std::string t = s.substr(b, e - b);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_csv(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : row) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(trim(cell));
  return out;
}

// parses a whole field as a finite double, or throws naming the field
double parse_number(const std::string& text, const std::string& file, int line,
                    const std::string& field) {
  double v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (text.empty()) throw InputError(file, line, "field '" + field + "' is empty");
  if (ec != std::errc() || ptr != last)
    throw InputError(file, line, "field '" + field + "' is not a number: '" + excerpt(text) + "'");
  if (!std::isfinite(v))
    throw InputError(file, line, "field '" + field + "' is not finite: '" + excerpt(text) + "'");
  return v;
}

void check_geographic(double lat, double lon, const std::string& file, int line,
                      const std::string& where_lat, const std::string& where_lon) {
  if (lat < -90.0 || lat > 90.0)
    throw InputError(file, line, where_lat + " " + std::to_string(lat) + " is outside [-90, 90]");
  if (lon < -180.0 || lon > 180.0)
    throw InputError(file, line, where_lon + " " + std::to_string(lon) + " is outside [-180, 180]");
}

// a site's id or name must be text a JSON record can carry (nlohmann refuses invalid UTF-8 when
// it writes)
void check_text(const std::string& text, const std::string& file, int line, const std::string& field) {
  if (!is_valid_utf8(text)) throw InputError(file, line, field + " is not valid UTF-8");
}

// records duplicates (same coordinates), checks the minimum count and that ids are unique
void finish(SiteSet& s, int last_line) {
  if (s.size() < 2)
    throw InputError(s.source, last_line,
                     "needs at least 2 sites, found " + std::to_string(s.size()));
  std::map<std::string, int> ids;
  for (int i = 0; i < s.size(); ++i) {
    if (s.id[i].empty()) continue;
    const auto [it, inserted] = ids.emplace(s.id[i], i);
    if (!inserted)
      throw InputError(s.source, s.line[i], "site id '" + excerpt(s.id[i]) + "' repeats site " + std::to_string(it->second) +
                                                (s.line[it->second] > 0 ? " (line " + std::to_string(s.line[it->second]) + ")" : ""));
  }
  std::map<std::pair<double, double>, int> seen;
  for (int i = 0; i < s.size(); ++i) {
    auto [it, inserted] = seen.emplace(std::make_pair(s.a[i], s.b[i]), i);
    if (!inserted) s.duplicates.emplace_back(it->second, i);
  }
}

}  // namespace

SiteSet parse_sites_csv(std::istream& in, const std::string& name) {
  SiteSet s;
  s.source = name;
  std::string row;
  int line = 0;
  int col_a = -1, col_b = -1, col_id = -1, col_name = -1;
  size_t columns = 0;
  std::string name_a, name_b;
  while (std::getline(in, row)) {
    ++line;
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (line == 1 && row.size() >= 3 && row.compare(0, 3, "\xEF\xBB\xBF") == 0) row.erase(0, 3);
    const std::string t = trim(row);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split_csv(row);
    if (col_a < 0) {  // the header
      std::map<std::string, int> index;
      for (size_t i = 0; i < cells.size(); ++i) index[lower(cells[i])] = static_cast<int>(i);
      auto pick = [&](std::initializer_list<const char*> names) {
        for (const char* n : names)
          if (index.count(n)) return index[n];
        return -1;
      };
      const int lat = pick({"lat", "latitude"}), lon = pick({"lon", "lng", "long", "longitude"});
      const int x = pick({"x"}), y = pick({"y"});
      col_id = pick({"id"}), col_name = pick({"name"});
      if (lat >= 0 && lon >= 0) {
        s.kind = CoordinateKind::Geographic;
        col_a = lat, col_b = lon, name_a = "lat", name_b = "lon";
      } else if (x >= 0 && y >= 0) {
        s.kind = CoordinateKind::Planar;
        col_a = x, col_b = y, name_a = "x", name_b = "y";
      } else {
        throw InputError(name, line, "header must name columns lat,lon (degrees) or x,y (metres); got '" + t + "'");
      }
      columns = cells.size();
      continue;
    }
    // more fields than the header names: with decimal commas ("6,88,-8,10") every value would
    // shift silently into the wrong column. Empty ones (a trailing comma) are harmless
    const bool wider = cells.size() > columns && std::any_of(cells.begin() + static_cast<long>(columns), cells.end(),
                                                             [](const std::string& c) { return !c.empty(); });
    if (cells.size() < columns || wider)
      throw InputError(name, line, "expected " + std::to_string(columns) + " fields, found " +
                                       std::to_string(cells.size()) +
                                       (wider ? " (decimals take a point, not a comma)" : ""));
    const double a = parse_number(cells[col_a], name, line, name_a);
    const double b = parse_number(cells[col_b], name, line, name_b);
    if (s.geographic()) {
      check_geographic(a, b, name, line, "lat", "lon");
    } else if (std::abs(a) > kMaxPlanar || std::abs(b) > kMaxPlanar) {
      // squared distances of larger values overflow; no field is this big
      throw InputError(name, line, std::string(std::abs(a) > kMaxPlanar ? "x" : "y") +
                                       " is outside +-1e8 m");
    }
    s.a.push_back(a);
    s.b.push_back(b);
    s.line.push_back(line);
    s.id.push_back(col_id >= 0 ? cells[col_id] : "");
    s.name.push_back(col_name >= 0 ? cells[col_name] : "");
    check_text(s.id.back(), name, line, "field 'id'");
    check_text(s.name.back(), name, line, "field 'name'");
  }
  if (col_a < 0) throw InputError(name, line, "file is empty: expected a header lat,lon or x,y");
  finish(s, line);
  return s;
}

SiteSet parse_sites_geojson(const std::string& text, const std::string& name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // report the line of the byte offset the parser stopped at
    const size_t upto = std::min(static_cast<size_t>(e.byte), text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError(name, line, std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number out of range (1e400), ...
    throw InputError(name, 0, std::string("invalid JSON: ") + e.what());
  }
  // a member that must be a string: anything else (a number, an object) is not that string
  auto is_text = [](const nlohmann::json& o, const char* key, const char* value) {
    return o.is_object() && o.contains(key) && o[key].is_string() && o[key].get<std::string>() == value;
  };
  if (!is_text(doc, "type", "FeatureCollection") || !doc.contains("features") || !doc["features"].is_array())
    throw InputError(name, 1, "expected a GeoJSON FeatureCollection with a 'features' array");
  SiteSet s;
  s.source = name;
  s.kind = CoordinateKind::Geographic;
  const auto& features = doc["features"];
  for (size_t i = 0; i < features.size(); ++i) {
    const std::string at = "features[" + std::to_string(i) + "]", field = at + ".geometry";
    const auto& f = features[i];
    if (!f.is_object() || !f.contains("geometry") || !f["geometry"].is_object())
      throw InputError(name, 0, field + ": missing geometry");
    const auto& g = f["geometry"];
    if (!is_text(g, "type", "Point"))
      throw InputError(name, 0, field + ".type: expected \"Point\"");
    if (!g.contains("coordinates") || !g["coordinates"].is_array() || g["coordinates"].size() < 2 ||
        !g["coordinates"][0].is_number() || !g["coordinates"][1].is_number())
      throw InputError(name, 0, field + ".coordinates: expected [lon, lat] numbers");
    const double lon = g["coordinates"][0].get<double>(), lat = g["coordinates"][1].get<double>();
    if (!std::isfinite(lat) || !std::isfinite(lon))
      throw InputError(name, 0, field + ".coordinates: not finite");
    check_geographic(lat, lon, name, 0, field + ".coordinates[1] (lat)", field + ".coordinates[0] (lon)");
    s.a.push_back(lat);
    s.b.push_back(lon);
    s.line.push_back(0);
    // a feature's id (RFC 7946 3.2: a string or a number), or properties.id; properties.name
    const nlohmann::json* props = f.contains("properties") && f["properties"].is_object() ? &f["properties"] : nullptr;
    const nlohmann::json* id = f.contains("id") ? &f["id"] : props && props->contains("id") ? &(*props)["id"] : nullptr;
    std::string id_text;
    if (id && id->is_string()) id_text = id->get<std::string>();
    else if (id && id->is_number_integer()) id_text = id->dump();
    else if (id && !id->is_null()) throw InputError(name, 0, at + ".id: expected a string or a whole number");
    std::string name_text;
    if (props && props->contains("name") && !(*props)["name"].is_null()) {
      if (!(*props)["name"].is_string()) throw InputError(name, 0, at + ".properties.name: expected a string");
      name_text = (*props)["name"].get<std::string>();
    }
    s.id.push_back(id_text);
    s.name.push_back(name_text);
  }
  finish(s, 0);
  return s;
}

SiteSet load_sites(const std::string& path) {
  const std::string text = read_text_file(path);
  const std::string ext = lower(path.substr(path.find_last_of('.') == std::string::npos ? path.size()
                                                                                         : path.find_last_of('.')));
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (ext == ".json" || ext == ".geojson" || (first != std::string::npos && text[first] == '{'))
    return parse_sites_geojson(text, path);
  std::istringstream csv(text);
  return parse_sites_csv(csv, path);
}

}  // namespace romie::planner
