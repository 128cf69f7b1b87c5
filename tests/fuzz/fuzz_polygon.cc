// The field-polygon reader and the grid on any bytes: a GeoJSON file's first polygon is the
// field, the others keep-outs, gridded at a spacing the input's length chooses (5 to 200 m).
#include "fuzz_input.h"
#include "planner/site_grid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = romie::fuzz::write("polygon.geojson", data, size);
  return romie::fuzz::accept_or_refuse([&] {
    std::vector<romie::planner::FieldPolygon> p = romie::planner::load_polygons_geojson(path);
    const romie::planner::FieldPolygon field = p[0];
    p.erase(p.begin());
    const double spacing[] = {5, 20, 50, 200};
    romie::planner::grid_sites(field, p, {spacing[size % 4], static_cast<double>(size % 90)});
  });
}
