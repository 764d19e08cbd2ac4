# CI variant of accumulation-steepest-ascent.yaml (seconds): a pile of 120 soft spheres
# instead of a thousand half glumes, three groups of the Table 5 path, one repeat.
name: accumulation-steepest-ascent-ci
rig: accumulation
specimen: {kind: sphere, material: glume, radius_mm: 2}
settings:
  specimens: 120
  cylinder_radius_mm: 12
  cylinder_height_mm: 80
  settle_time_s: 0.2
  lift_speed_mm_s: 250
  rest_time_s: 0.25
  image: {pixel_mm: 0.25}
time: {rayleigh_fraction: 0.2}
materials:
  - {name: glume, density_kg_m3: 1000, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
  - {materials: [glume, glume], restitution: 0.232, static_friction: 0.966, rolling_friction: 0.059}
factors:
  - {name: X1_restitution, parameter: restitution, pairs: [[glume, glume]]}
  - {name: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]]}
  - {name: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]]}
design:
  type: steepest_ascent
  start: [0.20, 0.85, 0.055]
  step: [0.10, 0.10, 0.010]
  points: 3
  labels: [A, C, E]
repeats: 1
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
study:
  source: Table 5 (groups A, C, E)
  responses: [22.11, 23.69, 24.93]
