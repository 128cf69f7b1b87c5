name: fuzz-seed
world: world.yaml
robot: romie.yaml
sites: sites.csv
seed: 3
world_seed: 2
planner: {solver: SAVINGS, objective: closed, start_site: 1}
mission: {drill_time_s: 30, time_cap_s: 900, max_recoveries: 2}
sensing: {lidar_beams: 90, lidar_layers: 2, lidar_vertical_fov_deg: 10}
navigation: {local_planner: astar, controller: regulated_pure_pursuit, grid_size_m: 20}
