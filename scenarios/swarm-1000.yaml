# Performance scenario: 1,000 sheep in ten flocks and ten herding shepherds in a 100 x 100 m
# field; every shepherd labels what it sees (grid method) every control tick. The benchmark
# of record runs it for a fixed simulated time: herdsim run scenarios/swarm-1000.yaml --set run.time_limit=60
world:
  size: [100, 100]
  physics_hz: 60
  control_hz: 2
goal:
  shape: circle
  centre: [12, 12]
  radius: 11
sheep:
  count: 1000
  robot: {radius: 0.15}
  placement:
    type: clusters
    clusters:
      - {centre: [30, 80], spread: 2.5, count: 100}
      - {centre: [50, 85], spread: 2.5, count: 100}
      - {centre: [70, 80], spread: 2.5, count: 100}
      - {centre: [85, 65], spread: 2.5, count: 100}
      - {centre: [80, 45], spread: 2.5, count: 100}
      - {centre: [60, 60], spread: 2.5, count: 100}
      - {centre: [40, 55], spread: 2.5, count: 100}
      - {centre: [75, 25], spread: 2.5, count: 100}
      - {centre: [55, 35], spread: 2.5, count: 100}
      - {centre: [25, 60], spread: 2.5, count: 100}
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.2
    n_nearest: 20
shepherds:
  count: 10
  vision_radius: 25
  view: individual
  behavior: herd
  params:
    speed: 0.8
flockid:
  method: grid
  comm_range: 1.0
  every: 1
run:
  time_limit: 3000
  seed: 1
