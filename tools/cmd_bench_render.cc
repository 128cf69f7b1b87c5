// romie bench-render RUNDIR: the cost of a frame of a finished run, in parts: drawing and reading
// back (llvmpipe), the text overlay included, and PNG encoding at each compression level; prints JSON.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "sim/render/chase.h"
#include "sim/render/png_file.h"
#include "sim/render/top_down.h"
#include "sim/report/scene_file.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct BenchRenderArgs {
  std::string run_dir, gl = "osmesa", camera = "overview";
  int frames = 20, width = 1280, height = 720;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// the median of the samples, in milliseconds
double median_ms(std::vector<double> s) {
  std::sort(s.begin(), s.end());
  return s.empty() ? 0 : 1e3 * s[s.size() / 2];
}

int run_bench_render(const BenchRenderArgs& a) {
  if (a.frames < 1 || a.frames > 10000) throw InputError("--frames", 0, "must be 1 to 10000");
  const auto t_start = std::chrono::steady_clock::now();
  const sim::Scene scene = sim::read_scene(a.run_dir);
  const double t_read = seconds_since(t_start);
  const auto t_ctx = std::chrono::steady_clock::now();
  auto gl = sim::make_gl_context(a.gl);
  const double ctx_s = seconds_since(t_ctx);
  std::vector<double> draw, encode[10];
  std::size_t bytes[10] = {};
  for (int k = 0; k < a.frames; ++k) {
    const double t = scene.end_t * k / std::max(1, a.frames - 1);
    const sim::TopDownView view = a.camera == "follow" ? sim::follow_view(scene, t, a.width, a.height) : sim::overview_view(scene, a.width, a.height);
    const auto t0 = std::chrono::steady_clock::now();
    const sim::Image img = a.camera == "chase" ? sim::render_chase(*gl, scene, t, a.width, a.height) : sim::render_top_down(*gl, scene, t, view);
    draw.push_back(seconds_since(t0));
    for (int level : {1, 2, 3, 6, 9}) {
      const auto t1 = std::chrono::steady_clock::now();
      bytes[level] += sim::png_bytes(img, level).size();
      encode[level].push_back(seconds_since(t1));
    }
  }
  nlohmann::json png = nlohmann::json::object();
  for (int level : {1, 2, 3, 6, 9})
    png[std::to_string(level)] = {{"encode_ms_median", median_ms(encode[level])}, {"kib_mean", bytes[level] / 1024.0 / a.frames}};
  const nlohmann::json out = {{"run_directory", a.run_dir}, {"backend", gl->backend()}, {"gl_renderer", gl->renderer()},
                              {"camera", a.camera},       {"width", a.width},         {"height", a.height},
                              {"frames", a.frames},       {"obstacles", scene.obstacles.size()}, {"sites", scene.sites.size()},
                              {"trajectory_samples", scene.trajectory.size()}, {"read_records_s", t_read}, {"context_start_s", ctx_s},
                              {"draw_and_read_back_ms_median", median_ms(draw)}, {"png_by_compression_level", png}};
  std::cout << out.dump(2) << std::endl;
  return 0;
}

}  // namespace

Command add_bench_render_command(CLI::App& app) {
  auto a = std::make_shared<BenchRenderArgs>();
  CLI::App* b = app.add_subcommand("bench-render", "the cost of a frame of a finished run: drawing, read-back, PNG encoding (prints JSON)");
  b->add_option("RUNDIR", a->run_dir, "a run directory (romie run's --out)")->required();
  b->add_option("--gl", a->gl, "osmesa or egl")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  b->add_option("--camera", a->camera, "overview, follow or chase")->check(CLI::IsMember({"overview", "follow", "chase"}))->capture_default_str();
  b->add_option("--frames", a->frames, "frames to time, spread over the run")->capture_default_str();
  b->add_option("--width", a->width, "pixels")->check(CLI::Range(64, 7680))->capture_default_str();
  b->add_option("--height", a->height, "pixels")->check(CLI::Range(64, 4320))->capture_default_str();
  return {b, [a] { return run_bench_render(*a); }};
}

}  // namespace romie::tools
