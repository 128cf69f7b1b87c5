# The gate's own test: the dense boulder field of boulder-field.yaml seen by a lidar with one ring
# (level, at the mast's height) instead of ROMIE's four. Boulders below the ring are never seen,
# so the robot drives into them. The collision bound is marked must_fail: this scenario passes
# only while the gate catches those collisions, and fails if a change stops them being counted.
name: one-ring-lidar
world: ../worlds/test-boulder-field.yaml
robot: ../robot/romie.yaml
sites: boulder-field.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 5000
sensing: {lidar_layers: 1}
# measured 2026-12-23 (seed 1): 6 collisions, 3 of 7 drilled (4 skipped stuck after 12
# recoveries), 708.4 s; with four rings the same field gives no collision and 7 of 7
# (boulder-field.yaml). The two must_fail bounds are what a working lidar would meet.
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 3 of
# 7 drilled, 4 skipped, 6 collisions, 703.4 s, 217.0 m driven, -0.01 m closest
expect:
  collisions: {max: 0, must_fail: true}
  drill_stops: {eq: 7, must_fail: true}
  completed: {eq: true}
