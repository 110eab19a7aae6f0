# The study's 40 x 40 m workspace with a team: 60 sheep in three flocks and three shepherds,
# each labelling what it sees (individual views) and coordinating on flocks.
world:
  size: [40, 40]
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
  count: 3
  start: [[20, 20, 0], [36, 36, 3.14159], [36, 4, 1.5708]]
  vision_radius: 10
  view: individual
  behavior: herd
  params:
    formation: arc
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 300
  seed: 1
