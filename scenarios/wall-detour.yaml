# Two sites with a 20 m wall between them (worlds/test-wall.yaml): the robot must go round it.
name: wall-detour
world: ../worlds/test-wall.yaml
robot: ../robot/romie.yaml
sites: wall-detour.sites.csv
seed: 1
planner: {objective: open, start_site: 0}
mission:
  drill_time_s: 30
  time_cap_s: 1200
