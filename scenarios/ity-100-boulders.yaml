# The 100 real Ity sites among the boulders: a full day's campaign and more.
name: ity-100-boulders
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_100.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 100000
# measured 2026-12-23 (seed 1): 100 of 100 drilled in 34472 s, no collision, 25247 m driven of
# 25263 m planned, 0.29 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 100
# of 100 drilled, 0 skipped, 0 collisions, 34482.5 s, 25247.5 m driven, 0.28 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 100 of 100 drilled, 0 skipped,
# 0 collisions, 34475.3 s, 25247.1 m driven, 0.22 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time -0.02 %, distance -0.00 %, at
# 1832x real time instead of 340x (issue 36)
physics: {robot_model: raycast}
expect:
  drill_stops: {eq: 100}
  collisions: {max: 0}
  time_to_complete_s: {near: 34472, tol_pct: 3}
  min_clearance_m: {min: 0.1}
  driven_over_planned: {max: 1.05}
