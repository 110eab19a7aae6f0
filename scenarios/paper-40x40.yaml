# The study's integrated experiment: a 40 x 40 m workspace, 60 sheep in three separate flocks,
# three shepherds that identify the flocks they see (grid labelling, 8-connectivity, 10 m
# vision, each its own view), line up behind a flock (line formation) and drive it into the
# goal, a 12 x 12 m pen in the bottom-left corner. A shepherd that sees no flock left to herd
# sweeps the field (shepherds.params.explore) until it finds one.
# Sheep model scaled by 0.125 m per unit: ra = 0.25 m (above the 0.2 m sheep diameter),
# rs = 8.1 m (inside the shepherds' vision), and at control_hz 4 the sheep flee at 0.5 m/s
# while the shepherds cruise at 0.8 m/s.
# The three flocks are 20 sheep each with a 0.3 m spread: at tick 0 each is one flock under the
# truth rule (connected components of all sheep within the 1 m comm range), 3 flocks for seeds
# 1-10 (tests/study/compare_runs_test.cpp checks it).
# Seeds 1-10 all bring the three flocks in (297-559 s of simulated time).
# Ten seeds: for s in $(seq 1 10); do herdsim run scenarios/paper-40x40.yaml --seed $s --out runs/paper-$s --quiet; done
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
  start: [[20, 18, 0], [20, 20, 0], [20, 22, 0]]
  vision_radius: 10
  behavior: herd
  params:
    speed: 0.8
flockid:
  method: grid
  comm_range: 1.0
  connectivity: 8
run:
  time_limit: 1200
  seed: 1
