# CI variant of incline-static-friction.yaml (seconds): one flat rigid block of 3 x 3 soft
# spheres stands in for the glumes, tilting mode from 24 deg at 4 deg/s, three levels, one
# repeat, a straight-line fit.
name: incline-static-friction-ci
rig: incline
specimen: {kind: block, material: glume, radius_mm: 4, count_x: 3, count_y: 3}
settings:
  mode: tilting
  placement: longitudinal
  specimens: 1
  plate_length_mm: 150
  plate_width_mm: 100
  start_angle_deg: 24
  tilt_rate_deg_s: 4
  max_angle_deg: 45
  settle_time_s: 0.05
  threshold_mm: 0.2
time: {rayleigh_fraction: 0.2}
materials:
  - {name: glume, density_kg_m3: 1000, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.3, static_friction: 0.625, rolling_friction: 0.0}
factors:
  - {name: x2_static_friction, parameter: static_friction, pairs: [[glume, steel]]}
design: {type: levels, levels: [0.50, 0.60, 0.70]}
repeats: 1
seed: 1
response: critical_angle_deg
target: {value: 32.48, quantity: glume_steel_sliding_angle}
analysis: {fit_degree: 1}
verification: {repeats: 1}
study:
  source: Table 3 (levels 0.50, 0.60, 0.70)
  responses: [27.87, 32.15, 36.54]
  calibrated: [0.625]
  verification: 32.13
