# Stroembom et al. 2014's success map: how many nearest neighbours n a sheep must follow
# for one shepherd to herd N sheep to the goal. The literature reports a sharp transition:
# success near 0 for n <= 5, near 1 for n >= N/2.
# Base: scenarios/strombom-N50.yaml (one shepherd with the published heuristic, the 150 x 150
# field scaled to 37.5 m, control at 2 Hz: one model step = 0.5 s). 2 x 7 points x 4 seeds =
# 56 runs; a run stops at success or at 1000 s (2000 model steps). A few minutes on 2 cores:
#   herdsim sweep scenarios/sweeps/strombom-n-vs-N.yaml --out runs/strombom-n-vs-N
# The table it made is in docs/strombom-n-vs-N.md.
scenario: ../strombom-N50.yaml
parameters:
  sheep.count: [20, 50]
  sheep.model.n_nearest: [1, 3, 5, 10, 20, 35, 49]
seeds: 4
base_seed: 1
set:
  run.time_limit: 1000
  output.trajectory: false
collect:
  - metrics.actual_flocks:last     # flocks at the end (1: the herd held together)
