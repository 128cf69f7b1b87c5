# Three planar sites on either side of a long barrier with one corridor 3.2 m wide through it
# (worlds/test-corridor.yaml): the robot must find the corridor and drive through it, not round.
name: corridor
world: ../worlds/test-corridor.yaml
robot: ../robot/romie.yaml
sites: corridor.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 30
  time_cap_s: 2000
# measured 2026-12-23 (seed 1): 3 of 3 drilled in 207.2 s through the corridor, no collision,
# 42.2 m driven of 42.7 planned (round an end of the barrier would be over 160 m), 0.42 m closest;
# bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 3 of
# 3 drilled, 0 skipped, 0 collisions, 204.3 s, 42.2 m driven, 0.41 m closest
expect:
  drill_stops: {eq: 3}
  collisions: {max: 0}
  time_to_complete_s: {near: 207, tol_pct: 10}
  distance_driven_m: {max: 60}
  min_clearance_m: {min: 0.1}
  sites: {others: drilled}
