#include "sim/report/frames.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/text_file.h"
#include "sim/render/chase.h"
#include "sim/render/png_file.h"
#include "sim/render/top_down.h"
#include "sim/report/overlay_file.h"

namespace romie::sim {

namespace {

std::string frame_name(std::size_t seq, const FrameTime& f, const std::string& camera) {
  char name[128];
  std::snprintf(name, sizeof name, "frames/%03zu-%s%s-%s.png", seq, f.kind.c_str(), f.site >= 0 ? ("-site" + std::to_string(f.site)).c_str() : "",
                camera.c_str());
  return name;
}

nlohmann::json to_json(const FrameFile& f) {
  nlohmann::json j = {{"file", f.file}, {"t", f.t}, {"kind", f.kind}, {"site", f.site >= 0 ? nlohmann::json(f.site) : nlohmann::json(nullptr)}, {"camera", f.camera}};
  if (f.overlay) j["overlay"] = true;
  return j;
}

}  // namespace

std::vector<FrameFile> render_frames(GlContext& gl, const std::string& dir, const std::vector<FrameTime>& times,
                                     const std::vector<std::string>& cameras, int width, int height) {
  const Scene scene = read_scene(dir);
  const std::map<long, SceneOverlay> overlays = read_overlays(dir);
  std::filesystem::create_directories(dir + "/frames");
  std::vector<FrameFile> made;
  const TopDownView overview = overview_view(scene, width, height);
  for (std::size_t k = 0; k < times.size(); ++k)
    for (const std::string& camera : cameras) {
      const FrameTime& f = times[k];
      FrameFile out{frame_name(k, f, camera), f.t, f.kind, camera, f.site};
      const auto at = overlays.find(overlay_key(f.t));
      const SceneOverlay* overlay = at == overlays.end() ? nullptr : &at->second;
      out.overlay = overlay != nullptr;
      if (camera == "chase") {
        write_png(dir + "/" + out.file, render_chase(gl, scene, f.t, width, height, "", overlay));
      } else {
        const TopDownView view = camera == "follow" ? follow_view(scene, f.t, width, height) : overview;
        write_png(dir + "/" + out.file, render_top_down(gl, scene, f.t, view, "", overlay));
      }
      made.push_back(out);
    }
  // the index: what was there, with these frames put in (by file name)
  std::map<std::string, nlohmann::json> index;
  const std::string index_path = dir + "/frames/frames.json";
  if (std::filesystem::exists(index_path)) {
    const nlohmann::json old = nlohmann::json::parse(read_text_file(index_path), nullptr, false);
    if (old.is_array())
      for (const nlohmann::json& e : old)
        if (e.is_object() && e.contains("file") && e["file"].is_string()) index[e["file"].get<std::string>()] = e;
  }
  for (const FrameFile& f : made) index[f.file] = to_json(f);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [file, e] : index) list.push_back(e);
  write_file_atomically(index_path, list.dump(1) + "\n", dir);
  return made;
}

}  // namespace romie::sim
