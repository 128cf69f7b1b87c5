# The 20 real Ity sites among 300 boulders, 60 rocks and the camp's equipment.
name: ity-20-boulders
world: ../worlds/ity-boulders.yaml
robot: ../robot/romie.yaml
sites: ../data/ity/ity_20.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 120
  time_cap_s: 30000
