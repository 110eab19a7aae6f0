# paper-40x40 with a coordinating team: the same workspace, flocks, sheep model and pen, but
# the three shepherds start apart (centre, top-right, bottom-right), share what they see
# (one labelling of the union of their views every tick) and surround a flock in an arc
# formation instead of a line. Compare with paper-40x40 (individual views, line formation).
# At tick 0 the truth rule finds the three flocks for seeds 1-10, as in paper-40x40.
# Seeds 1-10 all succeed (344-871 s of simulated time).
world:
  size: [40, 40]
  physics_hz: 60
  control_hz: 4
goal:
  shape: rectangle
  centre: [6, 6]
  size: [12, 12]
sheep:
  count: 60
  robot: {radius: 0.1, wheel_base: 0.15}
  placement:
    type: clusters
    clusters:
      - {centre: [12, 30], spread: 0.3, count: 20}
      - {centre: [28, 32], spread: 0.3, count: 20}
      - {centre: [30, 14], spread: 0.3, count: 20}
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.125
shepherds:
  count: 3
  start: [[20, 20, 0], [36, 36, 3.14159], [36, 4, 1.5708]]
  vision_radius: 10
  view: shared
  behavior: herd
  params:
    speed: 0.8
    formation: arc
flockid:
  method: grid
  comm_range: 1.0
  connectivity: 8
run:
  time_limit: 1200
  seed: 1
