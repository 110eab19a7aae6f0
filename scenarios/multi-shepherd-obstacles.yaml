# Four herding shepherds, 120 sheep in two flocks, and a barrier with a 12 m gateway between
# the flocks (top) and the goal (a 24 x 14 m pen in the bottom-left, large enough that
# sheep already delivered are mostly out of rs of the shepherds bringing the next flock). The shepherds start below the barrier, so they
# must plan (A* on the obstacle grid) to reach the flocks, then line up (line formation) and
# drive each flock through the gateway along its own A* route.
# Sheep model scaled by 0.125 m per unit (ra = 0.25 m, above the 0.2 m sheep diameter;
# rs = 8.1 m); at control_hz 4 the sheep flee at 0.5 m/s, the shepherds cruise at 0.8 m/s.
# Success: all 120 sheep in the pen (seeds 1-10: 8 succeed, in 524-786 s; seeds 7 and 10 end with 119 and 118).
world:
  size: [50, 50]
  physics_hz: 60
  control_hz: 4
  obstacles:
    - {type: rectangle, centre: [9.5, 24], size: [19, 2]}
    - {type: rectangle, centre: [40.5, 24], size: [19, 2]}
goal:
  shape: rectangle
  centre: [12.5, 7.5]
  size: [24, 14]
sheep:
  count: 120
  robot: {radius: 0.1, wheel_base: 0.15}
  placement:
    type: clusters
    clusters:
      - {centre: [14, 38], spread: 1.5, count: 60}
      - {centre: [36, 40], spread: 1.5, count: 60}
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.125
    n_nearest: 40
shepherds:
  count: 4
  start: [[44, 4, 1.5708], [46, 6, 1.5708], [44, 8, 1.5708], [46, 10, 1.5708]]
  vision_radius: 60
  view: shared
  behavior: herd
  params:
    speed: 0.8
    policy: largest
    flock_margin: 3.0
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 3000
  seed: 1
