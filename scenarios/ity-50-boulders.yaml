# The 50 real Ity sites among 300 boulders, 60 rocks and the camp's equipment.
name: ity-50-boulders
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_50.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 60000
# measured 2026-12-23 (seed 1): 50 of 50 drilled in 21759 s, no collision, 18048 m driven of
# 18056 m planned, 0.33 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 50
# of 50 drilled, 0 skipped, 0 collisions, 21758.2 s, 18047.8 m driven, 0.33 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 50 of 50 drilled, 0 skipped,
# 0 collisions, 21759.1 s, 18047.8 m driven, 0.36 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time +0.00 %, distance +0.00 %, at
# 1617x real time instead of 298x (issue 36)
physics: {robot_model: raycast}
expect:
  drill_stops: {eq: 50}
  collisions: {max: 0}
  time_to_complete_s: {near: 21759, tol_pct: 2}
  min_clearance_m: {min: 0.1}
  driven_over_planned: {max: 1.05}
  sites: {others: drilled}
