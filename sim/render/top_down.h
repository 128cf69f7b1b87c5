// Top-down orthographic map frames of a run at a simulated time, drawn from its records (the
// scenario and the RunRecord), so the live run and `romie render` of its directory draw the same:
// ground with a metric grid, obstacles' footprints, the planned route (dashed), the driven track
// up to that time, every site coloured by what it was then, and the robot at its recorded pose.
#pragma once

#include <Eigen/Core>

#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"
#include "sim/render/gl_context.h"

namespace romie::sim {

// the map's colours: distinct in hue and in grey level, so a grey-scale print still tells them apart
namespace palette {
struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb kGround{236, 232, 222}, kGrid{212, 206, 194}, kObstacle{92, 86, 80}, kPlanned{40, 90, 210}, kDriven{25, 25, 25};
constexpr Rgb kPending{255, 255, 255}, kDrilled{20, 140, 60}, kSkipped{235, 120, 20}, kNotReached{160, 160, 160}, kRobot{200, 20, 150};
}  // namespace palette

// what a top-down camera sees: `centre` in local metres, `width_m` across the image
struct TopDownView {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double width_m = 100;
  int width_px = 1280, height_px = 720;
  double metres_per_px() const { return width_m / width_px; }
  // the pixel (column, row from the top) of a local point
  Eigen::Vector2d pixel(const Eigen::Vector2d& p) const;
};

// the grid's spacing in metres: the 1-2-5 step that draws about ten lines across the view
double grid_step_m(const TopDownView& view);

// the whole field: every site and the driven track with a margin
TopDownView overview_view(const Scenario& s, const RunRecord& run, int width_px, int height_px);
// about 60 m across, centred on the robot at `t`
TopDownView follow_view(const RunRecord& run, double t, int width_px, int height_px);

// the robot's recorded pose at `t`: the last trajectory sample at or before it
TrajectorySample pose_at(const RunRecord& run, double t);

Image render_top_down(GlContext& gl, const Scenario& s, const RunRecord& run, double t, const TopDownView& view);

}  // namespace romie::sim
