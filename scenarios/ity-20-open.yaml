# The 20 real Ity sites on an empty field: the route from site 0, free end (the study's
# setting), drilling two minutes at each.
name: ity-20-open
world: ../worlds/ity-open.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 30000
