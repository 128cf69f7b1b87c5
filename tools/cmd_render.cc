// romie render RUNDIR: draws a finished run's frames again from its records (trajectory, events,
// scene.json), without physics: the run's own schedule and cameras, or other cameras (--camera)
// and a frame every S simulated seconds (--every). The same camera and time give the same PNG as
// the live run's. Frames go to RUNDIR/frames/ and are listed in frames/frames.json; report.html
// is written again to show them. The map and lidar overlays were recorded by the live run at its
// own frames' times (overlays/), so frames at other times are drawn without them, and it says so.
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "sim/render/gl_context.h"
#include "sim/report/frames.h"
#include "sim/report/html_report.h"
#include "sim/report/scene_file.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct RenderArgs {
  std::string run_dir, gl = "osmesa";
  std::vector<std::string> cameras;
  double every_s = 0;
};

int run_render(const RenderArgs& a) {
  sim::SnapshotSettings n = sim::read_snapshot_settings(a.run_dir);
  if (!a.cameras.empty()) n.cameras = a.cameras;
  if (a.every_s != 0) {
    if (!(a.every_s >= 1)) throw InputError("--every", 0, "must be at least 1 simulated second");
    n = {n.cameras, n.width, n.height, true, 0, false, false, true, a.every_s, n.overlays};  // start, every S, end
  }
  const std::vector<sim::FrameTime> times = sim::frame_times(n, a.run_dir);
  const std::unique_ptr<sim::GlContext> gl = sim::make_gl_context(a.gl);
  const std::vector<sim::FrameFile> made = sim::render_frames(*gl, a.run_dir, times, n.cameras, n.width, n.height);
  // the report shows the frames the directory now holds
  write_file_atomically(a.run_dir + "/report.html", sim::run_report_html(a.run_dir), a.run_dir);
  std::size_t bare = 0;
  for (const sim::FrameFile& f : made) std::cout << f.file << "\n", bare += !f.overlay;
  std::cerr << "romie render: " << made.size() << " frames into " << a.run_dir << "/frames (" << gl->backend() << ", " << gl->renderer() << ")\n";
  // overlays exist only where the live run recorded them
  if (!n.overlays.empty() && bare > 0)
    std::cerr << "romie render: " << bare << " of these frames show no map or lidar overlay: the run recorded them only at its own frames' times\n";
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* r = app.add_subcommand("render", "draw a finished run's frames again from its records, without physics");
  r->add_option("RUNDIR", a->run_dir, "a run directory (romie run's --out)")->required();
  r->add_option("--camera", a->cameras, "overview, follow or chase (repeatable; default: the run's own cameras)")->check(CLI::IsMember({"overview", "follow", "chase"}));
  r->add_option("--every", a->every_s, "a frame every S simulated seconds (with the start and the end) instead of the run's schedule")->check(kFinite);
  r->add_option("--gl", a->gl, "osmesa or egl")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  return {r, [a] { return run_render(*a); }};
}

}  // namespace romie::tools
