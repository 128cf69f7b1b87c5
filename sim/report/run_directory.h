// A run directory (formats in docs/run-directory.md): metrics.json, events.jsonl, trajectory.csv,
// route.geojson and obstacles.geojson (route_local.json and obstacles_local.json on a planar
// world), scene.json, and frames/ when it was rendered. Written whole into a temporary directory beside it and renamed into place, so a killed
// run never leaves a directory that looks complete and a rerun keeps no file of an earlier one.
// The one way a scenario is run into a directory (romie run, and romie check to come).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/mission/observer.h"
#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"
#include "sim/render/gl_context.h"
#include "sim/report/overlay_recorder.h"

namespace romie::sim {

// write `run` as the directory `dir`, replacing an earlier run directory there, with its frames
// (the scenario's snapshots) when `gl` is given; throws InputError naming `where` (the option that
// named it) when it cannot, or when `dir` exists and is not a run directory (it is never emptied);
// `overlays`, when the run recorded them, go into overlays/ before the frames are drawn
void write_run(const std::string& dir, const Scenario& scenario, const RunRecord& run, const std::string& where = "--out",
               GlContext* gl = nullptr, const std::vector<OverlayCapture>& overlays = {});

// throws InputError naming `where` unless `dir` can become a run directory: checked before a run,
// not after hours of it
void check_run_directory(const std::string& dir, const std::string& where = "--out");

// run the scenario with `seed` and the observers, then write its directory (see run_mission for
// `interrupt`); the scenario's overlays are recorded whether or not frames are drawn now, so
// `romie render` can draw them later; `gl_backend` ("osmesa", "egl"; "" for no frames) is started before the run, so a
// backend that cannot start fails before hours of physics, not after
RunRecord run_to_directory(const Scenario& scenario, std::uint64_t seed, const std::string& dir,
                           const std::vector<RunObserver*>& observers = {}, const std::string& where = "--out",
                           const std::atomic<bool>* interrupt = nullptr, const std::string& gl_backend = "");

// sites.csv's text, written when the sites were generated from a polygon: id, lat, lon (or x, y),
// readable as a site file (romie plan, a scenario's sites:)
std::string sites_csv(const planner::SiteSet& sites);

// trajectory.csv's text
std::string trajectory_csv(const Scenario& scenario, const RunRecord& run);

}  // namespace romie::sim
