# Regression: the built-in default (glass beads settling in a steel box), 30 000 steps.
# Used by tests/regression (the state digest after the steps is stored in reference.txt).
name: regression-settling
seed: 7
time: {duration_s: 1.0, rayleigh_fraction: 0.2}
materials:
  - {name: glass, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 2.0e8}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [glass, glass], restitution: 0.6, static_friction: 0.5, rolling_friction: 0.02}
  - {materials: [glass, steel], restitution: 0.5, static_friction: 0.4, rolling_friction: 0.01}
walls:
  - {name: box, type: box, mode: container, material: steel, min_m: [0, 0, 0], max_m: [0.03, 0.03, 0.06]}
particles:
  - material: glass
    fill: random
    count: 1500
    region: {type: box, min_m: [0.001, 0.001, 0.001], max_m: [0.029, 0.029, 0.059]}
    radius: {distribution: uniform, min_m: 0.0007, max_m: 0.0009}
    velocity_m_s: [0, 0, -0.5]
output: {interval_s: 1.0, vtk: false, checkpoint_every: 0}
