# CI variant of bounce-restitution.yaml (seconds): a single soft sphere stands in for the
# glume, three levels, two repeats. The physics is the same rig; only the specimen and the
# sizes are small.
name: bounce-restitution-ci
rig: bounce
specimen: {kind: sphere, material: glume, radius_mm: 2}
settings:
  drop_height_mm: 100
  plate_material: steel
time: {rayleigh_fraction: 0.1}
materials:
  - {name: glume, density_kg_m3: 400, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [glume, steel], restitution: 0.5, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: x1_restitution, parameter: restitution, pairs: [[glume, steel]]}
design:
  type: levels
  levels: [0.40, 0.50, 0.60]
repeats: 2
seed: 1
response: bounce_height_mm
target: {value: 23.04, quantity: glume_steel_bounce_height}
analysis: {fit_degree: 1}
verification: {repeats: 2}
study:
  source: Table 2 (levels 0.40, 0.50, 0.60)
  responses: [18.22, 27.14, 37.57]
  calibrated: [0.488]
  verification: 23.91
  verification_error_pct: 3.77
