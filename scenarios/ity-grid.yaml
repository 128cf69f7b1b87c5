# Sites from a polygon (the study's grid-based site selection): a block of the Ity field given
# as a GeoJSON Polygon with a hole (the core yard), gridded at 60 m with rows at 20 degrees from
# east, minus an inline keep-out (a pit). The generated sites are written to the run directory
# (sites.csv) and drilled among the ity-boulders obstacles.
name: ity-grid
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites:
  polygon: ity-grid.field.geojson
  spacing_m: 60
  orientation_deg: 20
  keep_out:
    - lat_lon: [[6.8724886, -8.1048996], [6.8724434, -8.1044472], [6.8728956, -8.104402], [6.8729408, -8.1048544]]
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 60
  time_cap_s: 10000
# measured 2026-12-23 (seed 1): 21 grid sites (24 cells' centres inside the block, one in the
# core yard and two in the pit left out), all drilled in 2574 s, no collision, 1220 m driven of
# 1225 m planned; bounds with a stated margin
expect:
  sites_total: {eq: 21}
  drill_stops: {eq: 21}
  collisions: {max: 0}
  time_to_complete_s: {near: 2574, tol_pct: 5}
  driven_over_planned: {max: 1.05}
