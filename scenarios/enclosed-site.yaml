# Five planar sites; site 2 stands inside a closed pen of walls (worlds/test-enclosed.yaml). The
# robot must see that no way leads in, skip it as enclosed, re-plan and drill the other four.
name: enclosed-site
world: ../worlds/test-enclosed.yaml
robot: ../robot/romie.yaml
sites: enclosed-site.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 3000
# measured 2026-12-23 (seed 1): site 2 skipped (enclosed) after one look round the pen, the other
# four drilled in 415.3 s with one re-plan, no collision, 74.5 m driven, 0.29 m closest; bounds
# with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 4 of
# 5 drilled, 1 skipped, 0 collisions, 401.0 s, 73.0 m driven, 0.22 m closest
expect:
  drill_stops: {eq: 4}
  sites_skipped: {eq: 1}
  replans: {min: 1}
  collisions: {max: 0}
  time_to_complete_s: {near: 415, tol_pct: 10}
  min_clearance_m: {min: 0.1}
  sites:
    2: {status: skipped, cause: enclosed}
    others: drilled
