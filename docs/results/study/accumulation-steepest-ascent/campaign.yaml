# Written by flail study: the campaign file with these values fed from the steps before it:
#   restitution glume-steel = 0.4868235071716047 (factor x1_restitution)
#   static_friction glume-steel = 0.630604653760398 (factor x2_static_friction)
name: study-accumulation-steepest-ascent
rig: accumulation
specimen: {kind: half_glume, fidelity: coarse}
settings:
  method: cylinder
  specimens: 200
  cylinder_radius_mm: 10
  cylinder_height_mm: 300
  fill: members
  phases: adaptive
  settle_time_s: 1.5
  lift_speed_mm_s: 50
  rest_time_s: 1.5
  image: {pixel_mm: 0.5, lower_fraction: 0.2, upper_fraction: 0.8}
time: {time_step_s: 2.5e-6}
contact: {member_damping: shared}
divergence: {max_overlap_fraction: 1.0}
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
  - {materials: [glume, glume], restitution: 0.232, static_friction: 0.966, rolling_friction: 0.059}
factors:
  - {name: X1_restitution, parameter: restitution, pairs: [[glume, glume]]}
  - {name: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]]}
  - {name: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]]}
design:
  type: steepest_ascent
  start: [0.20, 0.85, 0.055]
  step: [0.05, 0.05, 0.005]
  points: 5
  labels: [A, B, C, D, E]
repeats: 1
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
study:
  source: Table 5
  responses: [22.11, 22.39, 23.69, 24.21, 24.93]
