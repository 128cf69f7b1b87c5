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
