// A run's frames: rendered from its directory's records into DIR/frames/, one PNG per moment and
// camera, listed in DIR/frames/frames.json (file, t, kind, site, camera) for the report.
#pragma once

#include <string>
#include <vector>

#include "sim/render/gl_context.h"
#include "sim/report/scene_file.h"

namespace romie::sim {

struct FrameFile {
  std::string file;  // relative to the run directory: frames/004-drill-site18-overview.png
  double t = 0;
  std::string kind, camera;
  int site = -1;
  bool overlay = false;  // drawn with the map and lidar recorded at its time
};

// the frames of `times` by each camera into dir/frames (same names: same frames, replaced), and
// frames.json updated to list them with those already there; a frame at a time the run recorded
// overlays for (overlays/) shows them; throws RenderError or InputError
std::vector<FrameFile> render_frames(GlContext& gl, const std::string& dir, const std::vector<FrameTime>& times,
                                     const std::vector<std::string>& cameras, int width, int height);

}  // namespace romie::sim
