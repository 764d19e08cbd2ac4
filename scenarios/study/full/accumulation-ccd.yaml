# The study's central composite design for the glume-glume parameters (seed paper §3.2.2 (2),
# Tables 6-7, 3.2.3) with flail's study model (docs/study.md) on the pile of
# accumulation-steepest-ascent.yaml: three glume-glume factors coded -1.682, -1, 0, 1, 1.682
# at Table 6's levels, 8 factorial + 6 axial + 9 centre points in Table 7's order; the
# response surface is fitted to Y = relative error (%) of the angle to the measured
# 22.86 deg, ANOVA, optimum (least Y within the alpha sphere), verification at the optimum.
# Full scale, for a bigger machine (docs/study.md §4): 1 000 half glumes in a cylinder of
# radius 20 mm, five repeats per design point and five verification repeats (115 + 5 piles;
# one pile took 27-31 min on one core of the 2-core machine: scenarios/study/pile-size/
# pile-1000.yaml). The reduced campaign that ran is ../accumulation-ccd.yaml.
name: study-full-accumulation-ccd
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
  - {name: X1_restitution, parameter: restitution, pairs: [[glume, glume]], levels: [0.20, 0.22, 0.25, 0.28, 0.30]}
  - {name: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]], levels: [0.85, 0.89, 0.95, 1.01, 1.05]}
  - {name: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]], levels: [0.055, 0.057, 0.060, 0.063, 0.065]}
design:
  type: ccd
  alpha: 1.682
  coded_levels: [-1.682, -1, 0, 1, 1.682]
  centre_points: 9
repeats: 5
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
analysis: {rsm_response: relative_error_pct, goal: minimise, region: sphere}
verification: {repeats: 5}
study:
  source: Table 7
  responses: [2.95, 2.01, 1.57, 3.76, 1.43, 2.16, 3.22, 3.32, 0.90, 1.28, 0.39, 3.23, 0.41, 1.57, 1.49, 2.45, 0.70, 1.49, 2.45, 0.70, 0.70, 1.49, 0.70]
  calibrated: [0.232, 0.966, 0.059]
  verification: 22.69
  verification_error_pct: 0.74
