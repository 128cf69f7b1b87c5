// A run directory's overlays/ (what the overlay recorder took): per frame time an OctoMap
// (NNNNNNNNN-map.bt, the time in milliseconds) and the lidar's returns (NNNNNNNNN-lidar.csv),
// listed in overlays/overlays.json (t, files, voxel and return counts, the sensor's position).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/render/scene.h"
#include "sim/report/overlay_recorder.h"

namespace romie::sim {

// into dir/overlays (nothing when `captures` is empty)
void write_overlays(const std::string& dir, const std::vector<OverlayCapture>& captures, const std::string& where);

// by overlay_key(t); empty when the run recorded none; throws InputError naming the damaged file
std::map<long, SceneOverlay> read_overlays(const std::string& dir);

}  // namespace romie::sim
