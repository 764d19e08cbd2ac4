# The study's static friction sweep (seed paper §3.1.2, Table 3, Figure 6): five intact
# glumes with grain placed longitudinally on a Q235 plate; response the plate angle at
# which the first one slides. Fast mode: bisection on fixed-angle runs between 20 and 45
# deg to 0.1 deg. Levels 0.50-0.70 by 0.05, five repeats, quadratic fit inverted for the
# measured 32.48 deg, five verification repeats.
name: incline-static-friction
rig: incline
specimen: {kind: glume_with_grain, fidelity: coarse}
settings:
  mode: bisection
  placement: longitudinal
  specimens: 5
  plate_length_mm: 200
  plate_width_mm: 200
  plate_material: steel
  settle_time_s: 0.05
  hold_time_s: 0.5
  threshold_mm: 0.5
  bisection: {low_deg: 20, high_deg: 45, tolerance_deg: 0.1}
time: {rayleigh_fraction: 0.2}
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: x2_static_friction, parameter: static_friction, pairs: [[glume, steel]]}
design: {type: levels, from: 0.50, to: 0.70, step: 0.05}
repeats: 5
seed: 1
response: critical_angle_deg
target: {value: 32.48, quantity: glume_steel_sliding_angle}
analysis: {fit_degree: 2}
verification: {repeats: 5}
study:
  source: Table 3
  responses: [27.87, 30.04, 32.15, 33.52, 36.54]
  calibrated: [0.625]
  verification: 32.13
  verification_error_pct: 1.07
