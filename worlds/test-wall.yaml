# Test world: a 20 m wall across the straight line from the start (0, 0) to a goal at (20, 0),
# so a robot must detour around one of its ends. Planar: sites are x,y metres.
name: test-wall
ground:
  size_m: [200, 200]
  friction: 0.8
start: {xy: [0, 0], yaw_deg: 0}
obstacles:
  - {name: wall, box: [1, 20, 2], xy: [10, 0]}
