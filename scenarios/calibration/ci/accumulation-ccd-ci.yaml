# CI variant of accumulation-ccd.yaml (seconds): a pile of 60 soft spheres, the Table 6
# coding, 8 factorial + 6 axial + 1 centre point (15), one repeat; the response surface,
# ANOVA, optimum and one verification run.
name: accumulation-ccd-ci
rig: accumulation
specimen: {kind: sphere, material: glume, radius_mm: 2}
settings:
  specimens: 60
  cylinder_radius_mm: 9
  cylinder_height_mm: 60
  settle_time_s: 0.15
  lift_speed_mm_s: 250
  rest_time_s: 0.2
  image: {pixel_mm: 0.25}
time: {rayleigh_fraction: 0.2}
materials:
  - {name: glume, density_kg_m3: 1000, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
  - {materials: [glume, glume], restitution: 0.232, static_friction: 0.966, rolling_friction: 0.059}
factors:
  - {name: X1_restitution, parameter: restitution, pairs: [[glume, glume]], levels: [0.20, 0.22, 0.25, 0.28, 0.30]}
  - {name: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]], levels: [0.85, 0.89, 0.95, 1.01, 1.05]}
  - {name: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]], levels: [0.055, 0.057, 0.060, 0.063, 0.065]}
design:
  type: ccd
  alpha: 1.682
  coded_levels: [-1.682, -1, 0, 1, 1.682]
  centre_points: 1
repeats: 1
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
analysis: {rsm_response: relative_error_pct, goal: minimise, region: sphere}
verification: {repeats: 1}
