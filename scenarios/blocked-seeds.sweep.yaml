# A sweep: blocked-site over ten lidar-noise seeds and two solvers (20 variants, about 2 s each).
# `romie sweep scenarios/blocked-seeds.sweep.yaml --run --jobs 2` runs them into out/blocked-seeds;
# tools/slurm/ runs it as a Slurm job array, and the slurm test checks both give the same table.
scenario: blocked-site.yaml
axes:
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  planner.solver: [ITERATED_LIN_KERNIGHAN, PATH_CHEAPEST_ARC]
