# An open 50 x 50 m field: 50 sheep scattered uniformly (Stroembom model), one Stroembom
# shepherd collecting and driving them to a corner goal.
world:
  size: [50, 50]
goal:
  shape: circle
  centre: [6, 6]
  radius: 5
sheep:
  count: 50
  placement:
    type: uniform
    min: [15, 15]
    max: [45, 45]
  behavior: strombom
shepherds:
  count: 1
  start: [[45, 5, 1.5708]]
  vision_radius: 30
  behavior: strombom
flockid:
  method: grid
  comm_range: 1.5
run:
  time_limit: 600
  seed: 1
