# The study's steepest ascent for the glume-glume parameters (seed paper §3.2.2 (1), Table 5)
# with flail's study model (docs/study.md): coarse half glumes (grain peeled; 60 rigid
# spheres each) fill a Q235 cylinder (radius 10 mm) by exact random insertion, settle, the
# cylinder is lifted at 50 mm/s only until it clears the pile, and the angle of repose is
# measured on the binary side view once the pile is at rest. Five groups A-E from
# (0.20, 0.85, 0.055) by (0.05, 0.05, 0.005); Y = relative error to the measured 22.86 deg.
# Full scale, for a bigger machine (docs/study.md §4): 1 000 half glumes of coarse fidelity
# (the study gives no count) in a cylinder of radius 20 mm, five repeats per group (25 piles;
# one pile took 27-31 min on one core of the 2-core machine: scenarios/study/pile-size/
# pile-1000.yaml). The reduced campaign that ran is ../accumulation-steepest-ascent.yaml. The
# glume-steel values are fed by the study chain (scenarios/study/study.yaml); those here are
# flail's calibrated ones rounded.
name: study-full-accumulation-steepest-ascent
rig: accumulation
specimen: {kind: half_glume, fidelity: coarse}
settings:
  method: cylinder
  specimens: 1000
  cylinder_radius_mm: 20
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
  - {materials: [glume, steel], restitution: 0.4868, static_friction: 0.6306, rolling_friction: 0.048}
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
repeats: 5
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
study:
  source: Table 5
  responses: [22.11, 22.39, 23.69, 24.21, 24.93]
