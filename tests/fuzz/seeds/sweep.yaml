name: fuzz-sweep
scenario: base.yaml
axes:
  seed: [1, 2]
  planner.solver: [SAVINGS, ITERATED_LIN_KERNIGHAN]
  mission.drill_time_s: [10, 20]
exclude:
  - {seed: 2, mission.drill_time_s: 20}
sample: {count: 4, seed: 3}
