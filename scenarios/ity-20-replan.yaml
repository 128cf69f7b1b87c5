# A mission re-planned in the middle: the 20 Ity sites with an ore stockpile dumped on site 5,
# the tenth on the planned route (worlds/test-ity-stockpile.yaml). The robot finds it there,
# skips site 5, and re-plans the ten sites left from where it stands.
name: ity-20-replan
world: ../worlds/test-ity-stockpile.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 30000
# measured 2026-12-23 (seed 1): site 5 skipped (enclosed) at 6003 s, one re-plan of the ten left,
# 19 drilled in 12770 s, no collision, 12238 m driven, 0.36 m closest; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 19
# of 20 drilled, 1 skipped, 0 collisions, 12788.7 s, 12235.9 m driven, 0.24 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 19 of 20 drilled, 1 skipped,
# 0 collisions, 12792.0 s, 12236.6 m driven, 0.23 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time +0.03 %, distance +0.01 %, at
# 1272x real time instead of 253x (issue 36)
physics: {robot_model: raycast}
expect:
  drill_stops: {eq: 19}
  sites_skipped: {eq: 1}
  replans: {eq: 1}
  collisions: {max: 0}
  time_to_complete_s: {near: 12770, tol_pct: 2}
  min_clearance_m: {min: 0.1}
  sites:
    5: {status: skipped, cause: enclosed}
    others: drilled
