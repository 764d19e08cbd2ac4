# The study's static-friction sweep (seed paper §3.1.2, Table 3, Figure 6) with flail's study
# model (docs/study.md): an intact full-fidelity glume with its grain (one rigid body) laid
# lengthwise (long axis down the slope) on a Q235 plate that tilts at 5 deg/s from 20 deg
# after the specimen has come to rest; the response is the plate angle at which it begins to
# slide, read from the slip of its lowest point over the plate (criterion slip: the curved
# specimen rocks into a new rest as the plate steepens, which moves its centre without
# sliding). One specimen (the study's "first glume to slide" among identical ones is any of
# them); five repeats, each turned about the plate normal by up to 3 deg at random. Five
# levels 0.50-0.70, quadratic fit inverted for the measured 32.48 deg, five verification runs.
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
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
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
