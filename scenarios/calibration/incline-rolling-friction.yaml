# The study's rolling friction sweep (seed paper §3.1.2, Table 4, Figure 7): five intact
# glumes with grain placed transversely on a Q235 plate; response the plate angle at which
# the first one rolls. Bisection between 0.5 and 8 deg to 0.02 deg. Levels 0.030-0.050 by
# 0.005, five repeats, quadratic fit inverted for the measured 2.78 deg.
name: incline-rolling-friction
rig: incline
specimen: {kind: glume_with_grain, fidelity: coarse}
settings:
  mode: bisection
  placement: transverse
  specimens: 5
  plate_length_mm: 200
  plate_width_mm: 200
  settle_time_s: 0.05
  hold_time_s: 0.5
  threshold_mm: 0.5
  bisection: {low_deg: 0.5, high_deg: 8, tolerance_deg: 0.02}
time: {rayleigh_fraction: 0.2}
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: x3_rolling_friction, parameter: rolling_friction, pairs: [[glume, steel]]}
design: {type: levels, from: 0.030, to: 0.050, step: 0.005}
repeats: 5
seed: 1
response: critical_angle_deg
target: {value: 2.78, quantity: glume_steel_rolling_angle}
analysis: {fit_degree: 2}
verification: {repeats: 5}
study:
  source: Table 4
  responses: [1.70, 1.96, 2.35, 2.72, 2.97]
  calibrated: [0.048]
  verification: 2.69
  verification_error_pct: 3.23
