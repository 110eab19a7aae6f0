# The success map of the walled robot variant, scenarios/strombom-N50.yaml (differential-drive
# robots in a walled 150 x 150 u field, 2 Hz control, all sheep inside the goal disc), on the
# grid of the model's own map (scenarios/sweeps/strombom-2014.yaml): N in {20, 50, 100} x 17
# values of n x 20 seeds, 8,000 model steps (4,000 s at 2 Hz). Cells with n >= N - 1 repeat
# the n = N - 1 cell (a sweep is a full grid).
#   nice -n 10 herdsim sweep scenarios/sweeps/strombom-n-vs-N.yaml -j 2 --out runs/strombom-n-vs-N
# The tables, and what the walls, the geometry and the robots change: docs/strombom-2014.md.
scenario: ../strombom-N50.yaml
parameters:
  sheep.count: [20, 50, 100]
  sheep.model.n_nearest: [3, 5, 8, 10, 12, 15, 19, 20, 25, 30, 35, 40, 45, 49, 60, 75, 99]
seeds: 20
base_seed: 1
set:
  run.time_limit: 4000
  output.trajectory: false
collect:
  - metrics.actual_flocks:last     # flocks at the end (1: the herd held together)
