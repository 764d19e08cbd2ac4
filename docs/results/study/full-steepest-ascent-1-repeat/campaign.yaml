# The study's steepest ascent (Table 5) on the full scale's pile, one pile per group (issue #21):
# full/accumulation-steepest-ascent.yaml's rig and groups (1 000 coarse half glumes in a Q235
# cylinder of radius 20 mm, the groups A-E from (0.20, 0.85, 0.055) by (0.05, 0.05, 0.005)),
# run with one repeat instead of five so that the five piles fit one session on 2 cores (a pile
# of pile-1000.yaml took 27-31 min on a core, two side by side; these took 43-51 min). One pile's angle scatters by 2.7 deg (sd,
# scenarios/study/pile-size/pile-1000.yaml), about Table 5's whole rise from A to E (2.8 deg):
# this reads where the full pile stands along the path, not the trend inside it. The glume-steel
# values are flail's calibrated ones rounded (as in the full file).
#
# Run to the end on 2026-12-25 (binary of commit d3591d2; 43-51 min per pile, two side by side):
# A 31.21, B 33.56, C 33.75, D 37.10, E 33.60 deg (Table 5: 22.11 ... 24.93), best A; the
# 3-D surface fit 24.34, 20.41, 24.33, 23.61, 22.97 deg (docs/study.md section 3.4,
# docs/results/study/full-steepest-ascent-1-repeat/).
#
#   flail calibrate scenarios/study/full/accumulation-steepest-ascent-1-repeat.yaml --out runs/full-steepest-ascent-1 --jobs 2
name: study-full-pile-accumulation-steepest-ascent-1-repeat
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
repeats: 1
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
study:
  source: Table 5
  responses: [22.11, 22.39, 23.69, 24.21, 24.93]
