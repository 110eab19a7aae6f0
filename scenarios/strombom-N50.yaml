# Strömbom et al. (2014)'s single-shepherd experiment on robots in a walled field: the
# walled robot variant of scenarios/strombom-2014.yaml (the model in its own terms).
# One shepherd running the published heuristic and N = 50 Strömbom sheep with the published
# parameters, all differential-drive robots (radius 0.2 m, wheels 0.3 m apart, 1 m/s,
# 4 m/s^2), lengths scaled by 0.25 m per model unit (ra = 0.5 m, rs = 16.25 m). At
# control_hz 2 one model step is 0.5 s: sheep move at delta = 0.5 m/s, the shepherd at
# delta_s = 0.75 m/s (the published ratio 1.5). n_nearest = 35 (above the model's
# transition near N/2). Sheep avoidance is off: ra and the bodies keep them apart.
# What differs from the model, and what it does (measured in docs/strombom-2014.md):
#   walls       a 150 x 150 u (37.5 m) box instead of an unbounded plane: sheep that flee
#               into a wall or a corner stop there, and a shepherd that stops within
#               3 ra of them (the rule) can stand still for good; the walls also keep a
#               herd that breaks up from scattering, so some runs below the threshold
#               still succeed (7/20 at N = 20, n = 5, where the model fails);
#   start       sheep uniform in [48, 120]^2 u, the shepherd in the far corner behind them
#               (not at the goal); the goal disc (radius 24 u) in the near corner;
#   success     all 50 sheep inside the goal disc (goal.test all_inside), not the centre of
#               mass within 10 u: a single straggler fails the run;
#   robots      bodies 1.6 u wide against ra = 2 u, so the sheep crowd and push; turn-then-go
#               sheep cover less than delta in a step that changes their heading.
# Ten seeds: for s in $(seq 1 10); do herdsim run scenarios/strombom-N50.yaml --seed $s --out runs/n50-$s --quiet; done
# Its success map: scenarios/sweeps/strombom-n-vs-N.yaml (docs/strombom-2014.md, map 3).
world:
  size: [37.5, 37.5]
  physics_hz: 60
  control_hz: 2
goal:
  shape: circle
  centre: [6.5, 6.5]
  radius: 6
sheep:
  count: 50
  placement:
    type: uniform
    min: [12, 12]
    max: [30, 30]
  ranger: {rays: 0}
  behavior: strombom
  model:
    scale: 0.25
    n_nearest: 35
    avoidance: {enabled: false}
shepherds:
  count: 1
  start: [[34, 34, -2.356]]
  vision_radius: 60
  behavior: strombom
  params:
    strombom: {delta_s: 1.5, near_sheep: stop}
flockid:
  method: grid
  comm_range: 1.0
run:
  time_limit: 2000
  seed: 1
