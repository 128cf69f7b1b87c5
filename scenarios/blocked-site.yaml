# Six sites on a small planar field; site 3 lies under a 5 m x 5 m container. The robot must find
# that out with its lidar, skip site 3 with the reason, re-plan and drill the other five.
name: blocked-site
world: ../worlds/test-blocked.yaml
robot: ../robot/romie.yaml
sites: blocked-site.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 3000
# measured 2026-12-23 (seed 1): 5 drilled, site 3 skipped (enclosed), 481.3 s, no collision,
# 94.3 m driven of 90.2 planned, 0.21 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 5 of
# 6 drilled, 1 skipped, 0 collisions, 483.1 s, 94.7 m driven, 0.22 m closest
expect:
  drill_stops: {eq: 5}
  sites_skipped: {eq: 1}
  collisions: {max: 0}
  time_to_complete_s: {near: 481, tol_pct: 10}
  min_clearance_m: {min: 0.1}
  driven_over_planned: {max: 1.2}
  sites:
    3: {status: skipped, cause: enclosed}
    others: drilled
# frames show what the robot knew: its OctoMap and its last lidar scan
snapshots: {overlays: [map, lidar]}
