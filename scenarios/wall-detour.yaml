# Two sites with a 20 m wall between them (worlds/test-wall.yaml): the robot must go round it.
name: wall-detour
world: ../worlds/test-wall.yaml
robot: ../robot/romie.yaml
sites: wall-detour.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 30
  time_cap_s: 1200
# measured 2026-12-23 (seed 1): both sites drilled in 138.1 s, no collision, 32.3 m driven round
# the wall where the straight line is 20 m, 0.27 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 2 of
# 2 drilled, 0 skipped, 0 collisions, 137.2 s, 31.8 m driven, 0.22 m closest
expect:
  drill_stops: {eq: 2}
  collisions: {max: 0}
  time_to_complete_s: {near: 138, tol_pct: 10}
  distance_driven_m: {min: 25}
  min_clearance_m: {min: 0.1}
