// The chase camera: a perspective view from behind and above the robot at a simulated time, drawn
// from the Scene: the ground and its grid, obstacles as solids of their height (boulders as
// spheres), sites as discs in their status colour, the planned route and the driven track, and the
// robot from its URDF shapes (the auger lowered while it drills). Faces are shaded by their angle
// to a fixed light, computed here, so both GL backends give the same pixels.
#pragma once

#include <string>

#include "sim/render/gl_context.h"
#include "sim/render/scene.h"

namespace romie::sim {

// with `overlay`, the robot's map as voxel cubes and the lidar's returns as points
Image render_chase(GlContext& gl, const Scene& scene, double t, int width_px, int height_px, const std::string& title = "",
                   const SceneOverlay* overlay = nullptr);

// where a world point lands in that frame (column, row from the top)
Eigen::Vector2d chase_pixel(const Scene& scene, double t, int width_px, int height_px, const Eigen::Vector3d& point);

}  // namespace romie::sim
