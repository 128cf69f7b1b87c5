# Test world for scenarios/blocked-site.yaml: a container stands on the site at (40, 12).
name: test-blocked
ground:
  size_m: [200, 200]
  friction: 0.8
obstacles:
  - {name: container, box: [5, 5, 2.6], xy: [40, 12]}
  - {name: crate, box: [1.5, 1.5, 1.2], xy: [22, 0], yaw_deg: 30}
