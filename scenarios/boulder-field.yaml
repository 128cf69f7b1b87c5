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
