# Regression: a bonded beam of 40 spheres, clamped by a plate, struck by a falling ball,
# so that bonds break: the state digest and the break log after the steps are stored.
name: regression-bonded
seed: 3
time: {duration_s: 1.0, rayleigh_fraction: 0.2}
materials:
  - {name: straw, density_kg_m3: 800, poisson_ratio: 0.3, shear_modulus_pa: 1.0e8}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [straw, straw], restitution: 0.5, static_friction: 0.4, rolling_friction: 0.01}
  - {materials: [straw, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.01}
  - {materials: [steel, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0}
bond_types:
  - {name: beam, normal_stiffness_per_area_n_m3: 5.0e10, shear_stiffness_per_area_n_m3: 2.5e10,
     critical_normal_stress_pa: 2.0e6, critical_shear_stress_pa: 2.0e6, bonded_disk_scale: 0.8}
bonds: {type: beam, formation_time_s: 0}
walls:
  - {name: floor, type: plane, material: steel, point_m: [0, 0, 0], normal: [0, 0, 1]}
particles:
  - material: straw
    fill: lattice
    region: {type: box, min_m: [0, -0.002, 0.001], max_m: [0.04, 0.002, 0.003]}
    radius: {distribution: fixed, value_m: 0.001}
    contact_radius_scale: 1.05
  - material: steel
    fill: list
    spheres:
      - {position_m: [0.02, 0, 0.012], radius_m: 0.004, velocity_m_s: [0, 0, -3.0]}
output: {interval_s: 1.0, vtk: false, checkpoint_every: 0}
