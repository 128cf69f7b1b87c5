name: fuzz-geo
world: ity-open.yaml
robot: romie.yaml
sites: ity.csv
planner: {solver: QL, rl_params: study-code, objective: open}
