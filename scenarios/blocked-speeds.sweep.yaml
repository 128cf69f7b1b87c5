# The sweep benchmark of tools/slurm/README.md: blocked-site over 50 seeds and four top speeds
# (200 variants, about 2 s each). Slower top speeds take longer than blocked-site's expectation of
# 481 s +- 10 %, so those variants fail it: a sweep keeps the base's expectations.
scenario: blocked-site.yaml
axes:
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
         26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50]
  mission.max_speed_mps: [0.6, 0.8, 1.0, 1.2]
