# Test world: a dense boulder field (300 in 100 m x 100 m, one per 33 m^2) around the start, for
# local-navigation tests and for the cost of contacts and clearance in `romie bench-physics`.
name: test-boulder-field
ground:
  size_m: [400, 400]
  friction: 0.8
start: {xy: [0, 0], yaw_deg: 0}
generate:
  - name: boulder
    shape: sphere
    count: 300
    size: [0.2, 0.6]
    sink: 0.3
    keep_out_m: 3
    area: {min_xy: [-50, -50], max_xy: [50, 50]}
    seed: 1
