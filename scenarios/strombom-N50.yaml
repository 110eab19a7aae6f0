# Stroembom et al. 2014's single-shepherd experiment: one shepherd running the published
# heuristic (collect the farthest sheep / drive from behind) and N = 50 sheep in the
# 150 x 150 field, scaled by 0.25 m per model unit to 37.5 x 37.5 m (ra = 0.5 m, rs = 16.25 m).
# At control_hz 2 one model step is 0.5 s: sheep move at delta = 0.5 m/s, the shepherd at
# delta_s = 0.75 m/s (the published 1.5 ratio). n_nearest = 35 (>= N/2, where the model herds
# reliably). Success: all 50 sheep inside the goal in the bottom-left corner.
# Ten seeds: for s in $(seq 1 10); do herdsim run scenarios/strombom-N50.yaml --seed $s --out runs/n50-$s --quiet; done
world:
  size: [37.5, 37.5]
  physics_hz: 60
  control_hz: 2
goal:
  shape: circle
  centre: [6.5, 6.5]
  radius: 6
sheep:
  count: 50
  placement:
    type: uniform
    min: [12, 12]
    max: [30, 30]
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.25
    n_nearest: 35
shepherds:
  count: 1
  start: [[34, 34, -2.356]]
  vision_radius: 60
  behavior: strombom
  params:
    strombom: {delta_s: 1.5, near_sheep: stop}
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 2000
  seed: 1
