// Top-down orthographic map frames of a run at a simulated time, drawn from its Scene: ground with
// a metric grid, obstacles' footprints, the planned route (dashed), the driven track up to that
// time, every site coloured by what it was then and labelled, the robot at its recorded pose,
// optionally the robot's map and lidar returns then, and a caption, a legend and a scale bar a person can read the frame by.
#pragma once

#include <Eigen/Core>

#include "sim/render/gl_context.h"
#include "sim/render/scene.h"
#include "sim/render/text.h"

namespace romie::sim {

// the map's colours: distinct in hue and in grey level, so a grey-scale print still tells them
// apart (the route is also dashed and the track solid; skipped sites carry a cross)
namespace palette {
constexpr Rgb8 kGround{236, 232, 222}, kGrid{212, 206, 194}, kObstacle{92, 86, 80}, kPlanned{40, 90, 210}, kDriven{25, 25, 25};
constexpr Rgb8 kToDo{255, 255, 255}, kDrilled{20, 140, 60}, kSkipped{235, 120, 20}, kNotReached{160, 160, 160}, kRobot{200, 20, 150};
constexpr Rgb8 kText{20, 20, 20}, kPanel{250, 249, 245};
// overlays: the map's voxels bright on the dark obstacles they outline, lidar hits dark red on them
constexpr Rgb8 kMapped{250, 205, 0}, kLidarHit{190, 0, 30}, kLidarGround{90, 150, 230};
Rgb8 of_status(const std::string& status);  // to_do, drilled, skipped, not_reached
}  // namespace palette

// what a top-down camera sees: `centre` in local metres, `width_m` across the image
struct TopDownView {
  std::string camera = "overview";  // overview or follow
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
TopDownView overview_view(const Scene& scene, int width_px, int height_px);
// about 60 m across, centred on the robot at `t`
TopDownView follow_view(const Scene& scene, double t, int width_px, int height_px);

// "t = 1:51:56 (6717 s simulated)", as frames caption their time
std::string frame_clock(double t);
// the caption panel at a frame's top left: a title line over a line of detail, sized to the frame
void draw_caption(Image& img, const std::string& title, const std::string& detail);

// the frame, with its caption (`title` and the time), labels, legend and scale bar; with
// `overlay`, what the robot knew then drawn over the obstacles (and keyed in the legend)
Image render_top_down(GlContext& gl, const Scene& scene, double t, const TopDownView& view, const std::string& title = "",
                      const SceneOverlay* overlay = nullptr);

}  // namespace romie::sim
