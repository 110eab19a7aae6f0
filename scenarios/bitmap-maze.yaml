# A bitmap floor plan (maps/maze.png, 0.1 m per pixel; regenerate with
# /usr/bin/python3 scenarios/maps/make_maze.py): two staggered walls with gaps on opposite
# sides, a spur and three pillars. Two herding shepherds drive a 40-sheep flock from the top
# left along an A* route (right through the upper gap, left through the lower one) to the
# goal in the bottom-left corner.
world:
  size: [40, 40]
  physics_hz: 60
  control_hz: 2
  map:
    image: maps/maze.png
    metres_per_pixel: 0.1
    origin: [0, 0]
    threshold: 128
goal:
  shape: circle
  centre: [5, 5]
  radius: 4
sheep:
  count: 40
  robot: {radius: 0.15}
  placement:
    type: clusters
    clusters:
      - {centre: [8, 34], spread: 1.2, count: 40}
  ranger: {rays: 8, max_range: 1.0}
  behavior: strombom
  model:
    scale: 0.2
    n_nearest: 25
shepherds:
  count: 2
  start: [[2, 38, 0], [2, 36, 0]]
  vision_radius: 60
  view: shared
  behavior: herd
  params:
    speed: 0.8
    flock_margin: 2.5
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 2500
  seed: 1
