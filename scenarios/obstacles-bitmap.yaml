# Obstacles of every kind: a bitmap floor plan (maps/floorplan.png: a fence with a 10 m
# gateway across the middle and three pillars; regenerate with tools/make_floorplan.cpp)
# plus a rotated rectangle, a circle and a triangle. The sheep start in the top half and must
# be brought through the gateway to the goal in the bottom-left corner.
world:
  size: [40, 40]
  map:
    image: maps/floorplan.png
    metres_per_pixel: 0.1
    origin: [0, 0]
    threshold: 128
  obstacles:
    - {type: rectangle, centre: [12, 33], size: [3, 1], angle: 0.3}
    - {type: circle, centre: [28, 35], radius: 1.5}
    - {type: polygon, points: [[18, 25], [22, 25], [20, 28]]}
goal:
  shape: circle
  centre: [5, 5]
  radius: 4
sheep:
  count: 30
  placement:
    type: clusters
    clusters:
      - {centre: [10, 26], spread: 1.2, count: 15}
      - {centre: [30, 28], spread: 1.2, count: 15}
  behavior: strombom
shepherds:
  count: 1
  start: [[20, 37, -1.5708]]
  vision_radius: 12
  occlusion: true
  behavior: herd
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 400
  seed: 1
