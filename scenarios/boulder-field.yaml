# Seven sites in a dense boulder field (worlds/test-boulder-field.yaml, one boulder per 33 m^2):
# local navigation under stress.
name: boulder-field
world: ../worlds/test-boulder-field.yaml
robot: ../robot/romie.yaml
sites: boulder-field.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 5000
# measured 2026-12-23 (seed 1): 7 of 7 drilled in 885.9 s, no collision, 271.4 m driven of 268.0
# planned, 0.26 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 7 of
# 7 drilled, 0 skipped, 0 collisions, 885.5 s, 271.4 m driven, 0.25 m closest
expect:
  drill_stops: {eq: 7}
  collisions: {max: 0}
  time_to_complete_s: {near: 886, tol_pct: 10}
  min_clearance_m: {min: 0.1}
  driven_over_planned: {max: 1.2}
  sites: {others: drilled}
