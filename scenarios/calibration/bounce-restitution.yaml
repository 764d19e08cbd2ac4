# The study's restitution sweep (seed paper §3.1.1, Table 2, Figure 4): an intact glume with
# its grain dropped from 100 mm onto a Q235 plate, random orientation per repeat; response
# the largest gap of the specimen's lowest point above the plate after the first impact.
# Five levels 0.40-0.60 by 0.05, five repeats each, fitted by a quadratic and inverted for
# the measured 23.04 mm; five verification drops at the calibrated value.
# Expect about a minute per run (a coarse glume is 128 rigid spheres; dt = 0.1 Rayleigh).
name: bounce-restitution
rig: bounce
specimen: {kind: glume_with_grain, fidelity: coarse, spikelet: 0}
settings:
  drop_height_mm: 100
  plate_material: steel
  random_orientation: true
time: {rayleigh_fraction: 0.1}
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}   # Q235
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: x1_restitution, parameter: restitution, pairs: [[glume, steel]]}
design:
  type: levels
  from: 0.40
  to: 0.60
  step: 0.05
repeats: 5
seed: 1
response: bounce_height_mm
target: {value: 23.04, quantity: glume_steel_bounce_height}
analysis: {fit_degree: 2}
verification: {repeats: 5}
study:
  source: Table 2
  responses: [18.22, 22.83, 27.14, 31.96, 37.57]
  calibrated: [0.488]
  verification: 23.91
  verification_error_pct: 3.77
