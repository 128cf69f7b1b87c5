// Small site sets built inline for the planner tests.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/sites.h"

namespace romie::planner::testing {

// n planar sites uniform in a square of `side` metres, from a seed
inline SiteSet random_planar(int n, unsigned seed, double side = 1000.0) {
  SiteSet s;
  s.source = "random_" + std::to_string(n) + "_" + std::to_string(seed);
  s.kind = CoordinateKind::Planar;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  for (int i = 0; i < n; ++i) s.a.push_back(u(rng)), s.b.push_back(u(rng)), s.line.push_back(i + 2);
  return s;
}

// n geographic sites scattered within about `radius_deg` of a point near the Ity mine
inline SiteSet random_geographic(int n, unsigned seed, double radius_deg = 0.02) {
  SiteSet s;
  s.source = "geo_" + std::to_string(n) + "_" + std::to_string(seed);
  s.kind = CoordinateKind::Geographic;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-radius_deg, radius_deg);
  for (int i = 0; i < n; ++i) s.a.push_back(6.87 + u(rng)), s.b.push_back(-8.10 + u(rng)), s.line.push_back(i + 2);
  return s;
}

// n planar sites uniform in a strip `length` x `width` metres (a corridor), from a seed
inline SiteSet corridor(int n, double length, double width, unsigned seed) {
  SiteSet s;
  s.source = "corridor";
  s.kind = CoordinateKind::Planar;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(0.0, length), across(0.0, width);
  for (int i = 0; i < n; ++i) {
    s.a.push_back(along(rng));
    s.b.push_back(across(rng));
    s.line.push_back(i + 2);
  }
  return s;
}

// a soil-sampling survey: `lines` parallel lines `spacing` m apart, `per_line` sites `step` m
// apart along each, the lines slanted by `slant` m per m; each site jittered by up to 3 m and one
// in ten left out (sites not sampled), from a seed
inline SiteSet survey_lines(int lines, int per_line, double step, double spacing, double slant, unsigned seed) {
  SiteSet s;
  s.source = "survey";
  s.kind = CoordinateKind::Planar;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-3.0, 3.0), keep(0.0, 1.0);
  for (int j = 0; j < lines; ++j)
    for (int i = 0; i < per_line; ++i) {
      if (keep(rng) < 0.1) continue;
      s.a.push_back(i * step + jitter(rng));
      s.b.push_back(j * spacing + slant * i * step + jitter(rng));
      s.line.push_back(static_cast<int>(s.a.size()) + 1);
    }
  return s;
}

// a sampling grid on the axes: `lines` lines `spacing` m apart, `per_line` stations `step` m apart
inline SiteSet grid_lines(int lines, int per_line, double step, double spacing) {
  SiteSet s;
  s.source = "grid_" + std::to_string(lines) + "x" + std::to_string(per_line);
  s.kind = CoordinateKind::Planar;
  for (int j = 0; j < lines; ++j)
    for (int i = 0; i < per_line; ++i) s.a.push_back(i * step), s.b.push_back(j * spacing), s.line.push_back(int(s.a.size()) + 1);
  return s;
}

// n sites evenly on a circle: the optimal closed tour is the polygon
inline SiteSet circle(int n, double radius = 500.0) {
  SiteSet s;
  s.source = "circle";
  s.kind = CoordinateKind::Planar;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * ((i * 7) % n) / n;  // shuffled order around the circle
    s.a.push_back(radius * std::cos(t)), s.b.push_back(radius * std::sin(t)), s.line.push_back(i + 2);
  }
  return s;
}

// concentric rings about the origin, counts[k] sites on the ring of radius radii[k] at random
// angles, each jittered by up to 2 m, from a seed
inline SiteSet rings(const std::vector<int>& counts, const std::vector<double>& radii, unsigned seed) {
  SiteSet s;
  s.source = "rings";
  s.kind = CoordinateKind::Planar;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI), jitter(-2.0, 2.0);
  for (size_t k = 0; k < counts.size(); ++k)
    for (int i = 0; i < counts[k]; ++i) {
      const double t = angle(rng);
      s.a.push_back(radii[k] * std::cos(t) + jitter(rng));
      s.b.push_back(radii[k] * std::sin(t) + jitter(rng));
      s.line.push_back(static_cast<int>(s.a.size()) + 1);
    }
  return s;
}

}  // namespace romie::planner::testing
