# A large open field: 1,000 sheep in a 100 x 100 m arena and four shepherds sharing their
# views. Outputs are thinned (metrics and trajectory every 10 control ticks = 1 s) to keep
# the trajectory small.
world:
  size: [100, 100]
goal:
  shape: rectangle
  centre: [10, 10]
  size: [16, 16]
sheep:
  count: 1000
  placement:
    type: uniform
    min: [25, 25]
    max: [95, 95]
  behavior: strombom
shepherds:
  count: 4
  start: [[95, 5, 1.5708], [95, 50, 3.14159], [50, 95, -1.5708], [5, 95, -1.5708]]
  vision_radius: 20
  view: shared
  behavior: herd
flockid:
  method: grid
  comm_range: 1.5
run:
  time_limit: 900
  seed: 1
output:
  metrics_every: 10
  trajectory_every: 10
