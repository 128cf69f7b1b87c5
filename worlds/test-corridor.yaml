# Test world for scenarios/corridor.yaml: a barrier 8 m thick from y = -60 to 60 at x = 10..18,
# with one corridor 3.2 m wide through it at y = 0. Going round an end is over 120 m longer.
name: test-corridor
ground:
  size_m: [300, 300]
  friction: 0.8
start: {xy: [0, 0], yaw_deg: 0}
obstacles:
  - {name: barrier-north, box: [8, 58.4, 2], xy: [14, 30.8]}
  - {name: barrier-south, box: [8, 58.4, 2], xy: [14, -30.8]}
