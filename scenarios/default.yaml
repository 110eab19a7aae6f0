# The quick default: 20 sheep in two small flocks, one herding shepherd, at most 60 s in a 20 x 20 m
# field. Runs in a few seconds: ./build/app/herdsim run scenarios/default.yaml
# Every key and its default: scenarios/README.md.
world:
  size: [20, 20]
goal:
  shape: circle
  centre: [3, 3]
  radius: 2.5
sheep:
  count: 20
  placement:
    type: clusters
    clusters:
      - {centre: [12, 14], spread: 0.8, count: 12}
      - {centre: [16, 8], spread: 0.8, count: 8}
  behavior: strombom
shepherds:
  count: 1
  start: [[18, 18, 3.14159]]
  vision_radius: 10
  behavior: herd
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 60
  seed: 1
