# The study's 40 x 40 m workspace: 60 sheep in three separate flocks, one shepherd that
# identifies the flocks it sees (grid labelling, 8-connectivity) and herds them one by one
# into the goal in the bottom-left corner.
world:
  size: [40, 40]
  physics_hz: 60
  control_hz: 10
goal:
  shape: circle
  centre: [5, 5]
  radius: 4
sheep:
  count: 60
  placement:
    type: clusters
    clusters:
      - {centre: [12, 30], spread: 1.2, count: 20}
      - {centre: [28, 32], spread: 1.2, count: 20}
      - {centre: [30, 14], spread: 1.2, count: 20}
  behavior: strombom
shepherds:
  count: 1
  start: [[20, 20, 0]]
  vision_radius: 10
  behavior: herd
flockid:
  method: grid
  comm_range: 1.0
  connectivity: 8
run:
  time_limit: 300
  seed: 1
