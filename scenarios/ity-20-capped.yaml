# The 20 Ity sites on the open field with a simulated-time cap of one hour, far short of the
# 3.6 hours the mission needs: the run must end at the cap and say so (completed: false,
# end_reason time_cap, the sites it did not get to marked not_reached), not pass as done.
name: ity-20-capped
world: ../worlds/ity-open.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 3600
# measured 2026-12-23 (seed 1): 6 drilled, 14 not reached, ended at the cap (3600 s), no
# collision, 3357 m driven; bounds with a stated margin
# re-measured 2026-12-23 with the lidar's GJK ray cast (no phantom returns past a face's edge): 6 of
# 20 drilled, 0 skipped, 0 collisions, ended at 3600.0 s (time_cap), 3357.3 m driven, 5.00 m closest
# re-measured 2026-12-23 on the ray-cast wheel model (below): 6 of 20 drilled, 0 skipped,
# 0 collisions, 3600.0 s, 3357.8 m driven, 5.00 m closest. Against the multibody
# (romie fidelity): the same drill stops, skips and collisions, time +0.00 %, distance +0.01 %, at
# 1517x real time instead of 267x (issue 36)
physics: {robot_model: raycast}
expect:
  completed: {eq: false}
  end_reason: {eq: time_cap}
  sim_time_s: {eq: 3600}
  drill_stops: {min: 5, max: 7}
  sites_not_reached: {min: 13, max: 15}
  collisions: {max: 0}
