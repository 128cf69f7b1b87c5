# Test world for scenarios/enclosed-site.yaml: a closed pen of four 2 m walls (8 m x 8 m inside)
# round the site at (30, 0). No way in: the robot must find that out and give the site up.
name: test-enclosed
ground:
  size_m: [200, 200]
  friction: 0.8
start: {xy: [0, 0], yaw_deg: 0}
obstacles:
  - {name: pen-west, box: [1, 10, 2], xy: [25.5, 0]}
  - {name: pen-east, box: [1, 10, 2], xy: [34.5, 0]}
  - {name: pen-north, box: [10, 1, 2], xy: [30, 4.5]}
  - {name: pen-south, box: [10, 1, 2], xy: [30, -4.5]}
