# Written by flail study: the campaign file with these values fed from the steps before it:
#   restitution glume-steel = 0.4868235071716047 (factor x1_restitution)
name: study-incline-sliding
rig: incline
specimen: {kind: glume_with_grain, fidelity: full, spikelet: 0}
settings:
  mode: tilting
  placement: longitudinal
  specimens: 1
  criterion: slip
  slip_speed_mm_s: 1
  threshold_mm: 0.5
  settle_time_s: 0.3
  start_angle_deg: 20
  tilt_rate_deg_s: 5
  max_angle_deg: 50
  yaw_deg: 3
time: {time_step_s: 2.5e-6}
contact: {member_damping: shared}
divergence: {max_overlap_fraction: 1.0}
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: x2_static_friction, parameter: static_friction, pairs: [[glume, steel]]}
design:
  type: levels
  from: 0.50
  to: 0.70
  step: 0.05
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
