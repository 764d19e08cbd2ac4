# The study's rolling-friction sweep (seed paper §3.1.2, Table 4, Figure 7) with flail's study
# model (docs/study.md): an intact full-fidelity glume with its grain (one rigid body) laid
# across the slope (long axis along the tilt axis) on a Q235 plate that tilts at 2 deg/s from
# 0 deg after the specimen has come to rest; the response is the plate angle at which it
# begins to roll (its centre moves 0.5 mm over the plate). Five repeats, each turned about
# the plate normal by up to 3 deg at random. Five levels 0.030-0.050, quadratic fit inverted
# for the measured 2.78 deg, five verification runs. The rigid sphere shell of the glume rolls
# over its spheres: the angle at which it tips from one to the next (about 6 deg at full
# fidelity) can exceed the rolling friction's (docs/study.md §3).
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
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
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
