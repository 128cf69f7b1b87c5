# The 20 real Ity sites among 300 boulders, 60 rocks and the camp's equipment.
name: ity-20-boulders
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 30000
# measured 2026-12-23 (seed 1): 20 of 20 drilled in 12873 s, no collision, 12224 m driven of
# 12226 m planned, 0.36 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 20
# of 20 drilled, 0 skipped, 0 collisions, 12866.6 s, 12224.0 m driven, 3.03 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 20 of 20 drilled, 0 skipped,
# 0 collisions, 12869.8 s, 12224.3 m driven, 0.40 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time +0.02 %, distance +0.00 %, at
# 1460x real time instead of 264x (issue 36)
physics: {robot_model: raycast}
expect:
  drill_stops: {eq: 20}
  collisions: {max: 0}
  time_to_complete_s: {near: 12873, tol_pct: 2}
  min_clearance_m: {min: 0.1}
  driven_over_planned: {max: 1.05}
