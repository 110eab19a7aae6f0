# An open 50 x 50 m field: 50 sheep scattered uniformly (Stroembom model, 0.25 m per unit,
# n_nearest 35), one Stroembom shepherd that sees the whole field collecting and driving them
# into a 12 x 12 m pen in the bottom-left corner (seeds 1-8 all succeed, in 459-660 s).
world:
  size: [50, 50]
  physics_hz: 60
  control_hz: 2
goal:
  shape: rectangle
  centre: [6, 6]
  size: [12, 12]
sheep:
  count: 50
  placement:
    type: uniform
    min: [15, 15]
    max: [45, 45]
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.25
    n_nearest: 35
shepherds:
  count: 1
  start: [[45, 5, 1.5708]]
  vision_radius: 70
  behavior: strombom
flockid:
  method: grid
  comm_range: 1.5
run:
  time_limit: 2000
  seed: 1
