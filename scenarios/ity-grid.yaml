# Sites from a polygon (the study's grid-based site selection): a block of the Ity field given
# as a GeoJSON Polygon with a hole (the core yard), gridded at 60 m with rows at 20 degrees from
# east, minus an inline keep-out (a pit). The generated sites are written to the run directory
# (sites.csv) and drilled among the ity-boulders obstacles.
name: ity-grid
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites:
  polygon: ity-grid.field.geojson
  spacing_m: 60
  orientation_deg: 20
  keep_out:
    - lat_lon: [[6.8725597, -8.105159], [6.8725959, -8.1047791], [6.8729215, -8.1047972], [6.8729396, -8.1051409]]
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 10000
# measured 2026-12-23 (seed 1): 20 grid sites (22 cells' centres inside the block; the core
# yard's hole and the pit leave one out each), all drilled in 2470 s, no collision, 1185 m driven of
# 1190 m planned; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 20
# of 20 drilled, 0 skipped, 0 collisions, 2470.9 s, 1185.1 m driven, 3.98 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 20 of 20 drilled, 0 skipped,
# 0 collisions, 2470.1 s, 1184.9 m driven, 3.84 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time -0.03 %, distance -0.02 %, at
# 2646x real time instead of 497x (issue 36)
physics: {robot_model: raycast}
expect:
  sites_total: {eq: 20}
  drill_stops: {eq: 20}
  collisions: {max: 0}
  time_to_complete_s: {near: 2470, tol_pct: 5}
  driven_over_planned: {max: 1.05}
