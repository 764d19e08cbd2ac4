# CI variant of incline-rolling-friction.yaml (seconds): one rigid cylinder of 4 soft
# spheres placed transversely, bisection between 1 and 5 deg to 0.05 deg, three levels, one
# repeat, a straight-line fit.
name: incline-rolling-friction-ci
rig: incline
specimen: {kind: cylinder, material: glume, radius_mm: 4, spheres: 4}
settings:
  mode: bisection
  placement: transverse
  specimens: 1
  plate_length_mm: 150
  plate_width_mm: 100
  settle_time_s: 0.05
  hold_time_s: 0.4
  threshold_mm: 0.2
  bisection: {low_deg: 1, high_deg: 5, tolerance_deg: 0.05}
time: {rayleigh_fraction: 0.2}
materials:
  - {name: glume, density_kg_m3: 1000, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.3, static_friction: 0.8, rolling_friction: 0.048}
factors:
  - {name: x3_rolling_friction, parameter: rolling_friction, pairs: [[glume, steel]]}
design: {type: levels, levels: [0.030, 0.040, 0.050]}
repeats: 1
seed: 1
response: critical_angle_deg
target: {value: 2.78, quantity: glume_steel_rolling_angle}
analysis: {fit_degree: 1}
verification: {repeats: 1}
study:
  source: Table 4 (levels 0.030, 0.040, 0.050)
  responses: [1.70, 2.35, 2.97]
  calibrated: [0.048]
  verification: 2.69
