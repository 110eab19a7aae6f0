# Strömbom et al. (2014)'s success map in the model's own terms: how many nearest neighbours
# n a sheep must follow for one shepherd to bring N sheep to the goal. The published model
# fails for n <= 5 and succeeds above a threshold near n = N/2, in several hundred steps.
# Base: scenarios/strombom-2014.yaml (holonomic agents, no walls, one model step per tick,
# success = centre of mass within 10 u of the goal, 8,000 steps). 3 x 17 points x 20 seeds.
# A sweep is a full grid, so n >= N - 1 (every other sheep) repeats across the n values
# above N - 1: those cells are the n = N - 1 cell again (same seeds, identical runs).
#   nice -n 10 herdsim sweep scenarios/sweeps/strombom-2014.yaml -j 2 --out runs/strombom-2014
# The same map with differential-drive sheep:
#   ... --set sheep.robot.kinematics=differential --out runs/strombom-2014-differential
# The tables are in docs/strombom-2014.md (with the walled robot variant, strombom-n-vs-N.yaml).
scenario: ../strombom-2014.yaml
parameters:
  sheep.count: [20, 50, 100]
  sheep.model.n_nearest: [3, 5, 8, 10, 12, 15, 19, 20, 25, 30, 35, 40, 45, 49, 60, 75, 99]
seeds: 20
base_seed: 1
set:
  output.trajectory: false
collect:
  - metrics.actual_flocks:last     # flocks at the end (1: the herd held together)
