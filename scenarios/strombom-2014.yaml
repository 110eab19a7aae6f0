# Strömbom et al. (2014), "Solving the shepherding problem: heuristics for herding
# autonomous, interacting agents", J. R. Soc. Interface 11:20140719 -- the model in its own
# terms: point-like agents on an unbounded plane, one model step per control tick.
#
#   units      sheep.model.scale 1: one model unit = 1 m, so every position below reads in
#              model units; control_hz 1: one model step = 1 s, so delta = 1 u/step = 1 m/s.
#   plane      world.walls false and no obstacles: nothing to hit anywhere (checked in
#              tests/behaviors/scenario_regression_test.cpp). The 450 x 450 field only frames
#              the renders; robots may leave it (a herd that fails to form can wander off).
#   start      goal G = (150, 150); the shepherd at G; the N sheep i.i.d. uniform in
#              G + [75, 150]^2 with uniformly random headings (placement rejects only
#              overlapping bodies, 0.4 u wide against 75 u of room).
#   agents     holonomic robots of radius 0.2 u (a tenth of ra): each step is delta (sheep)
#              or delta_s (shepherd) in the rule's direction, bodies still collide; no
#              ranger, avoidance off (ra keeps the sheep apart, as in the model).
#   parameters the published ones (the defaults of sheep.model and shepherds.params.strombom):
#              ra 2, rs 65, h 0.5, c 1.05, rho_a 2, rho_s 1, e 0.3, delta 1, p_graze 0.05,
#              delta_s 1.5, shepherd noise 0.3, stop within 3 ra of any sheep; the shepherd
#              sees every sheep. N = 50, n = 25 (the model's transition is near n = N/2:
#              vary them as scenarios/sweeps/strombom-2014.yaml does).
#   success    goal.test gcm_within: the herd's centre of mass within 10 u of G, before the
#              8,000-step limit.
# Results and the walled robot variant: docs/strombom-2014.md.
#   herdsim run scenarios/strombom-2014.yaml --seed 3 --set sheep.model.n_nearest=40
world:
  size: [450, 450]
  walls: false
  physics_hz: 10
  control_hz: 1
goal:
  shape: circle
  centre: [150, 150]
  radius: 10
  test: gcm_within
sheep:
  count: 50
  placement:
    type: uniform
    min: [225, 225]
    max: [300, 300]
  robot: {kinematics: holonomic, radius: 0.2, max_wheel_speed: 2}
  ranger: {rays: 0}
  behavior: strombom
  model:
    scale: 1
    n_nearest: 25
    avoidance: {enabled: false}
shepherds:
  count: 1
  start: [[150, 150, 0.785]]
  vision_radius: 1000
  robot: {kinematics: holonomic, radius: 0.2, max_wheel_speed: 2}
  ranger: {rays: 0}
  behavior: strombom
  params:
    strombom: {delta_s: 1.5, e: 0.3, near_factor: 3, near_sheep: stop}
    avoidance: {enabled: false}
flockid:          # only the metrics use it (the strombom shepherd sees sheep, not flocks)
  method: exact
  comm_range: 4   # sheep within 2 ra count as one flock
  every: 10
run:
  time_limit: 8000
output:
  metrics_every: 20
