# The 100 real Ity sites among the boulders: a full day's campaign and more.
name: ity-100-boulders
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_100.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 100000
