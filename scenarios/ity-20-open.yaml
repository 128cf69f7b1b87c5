# The 20 real Ity sites on an empty field: the route from site 0, free end (the study's
# setting), drilling two minutes at each.
name: ity-20-open
world: ../worlds/ity-open.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 30000
# measured 2026-12-23 (seed 1): 20 of 20 drilled in 12867 s, no collision, 12224 m driven of
# 12226 m planned; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 20
# of 20 drilled, 0 skipped, 0 collisions, 12866.9 s, 12224.3 m driven, 5.00 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 20 of 20 drilled, 0 skipped,
# 0 collisions, 12865.1 s, 12224.6 m driven, 5.00 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time -0.01 %, distance +0.00 %, at
# 1496x real time instead of 262x (issue 36)
physics: {robot_model: raycast}
expect:
  drill_stops: {eq: 20}
  collisions: {max: 0}
  time_to_complete_s: {near: 12867, tol_pct: 2}
  driven_over_planned: {max: 1.05}
