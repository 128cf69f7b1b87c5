# Test world for scenarios/ity-20-replan.yaml: the empty Ity field (as ity-open.yaml) with an ore
# stockpile, 6 m x 6 m, dumped on Ity-20 site 5, the tenth on the planned route.
name: test-ity-stockpile
origin: {lat: 6.87484, lon: -8.10309}
ground:
  size_m: [4000, 4000]
  friction: 0.8
obstacles:
  - {name: ore-stockpile, box: [6, 6, 3], xy: [1542.4, -1056.0]}
