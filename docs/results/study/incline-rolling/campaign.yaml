# Written by flail study: the campaign file with these values fed from the steps before it:
#   restitution glume-steel = 0.4868235071716047 (factor x1_restitution)
#   static_friction glume-steel = 0.630604653760398 (factor x2_static_friction)
name: study-incline-rolling
rig: incline
specimen: {kind: glume_with_grain, fidelity: full, spikelet: 0}
settings:
  mode: tilting
  placement: transverse
  specimens: 1
  criterion: displacement
  threshold_mm: 0.5
  settle_time_s: 0.3
  start_angle_deg: 0
  tilt_rate_deg_s: 2
  max_angle_deg: 20
  yaw_deg: 3
time: {time_step_s: 2.5e-6}
contact: {member_damping: shared}
divergence: {max_overlap_fraction: 1.0}
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
factors:
  - {name: x3_rolling_friction, parameter: rolling_friction, pairs: [[glume, steel]]}
design:
  type: levels
  from: 0.030
  to: 0.050
  step: 0.005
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
