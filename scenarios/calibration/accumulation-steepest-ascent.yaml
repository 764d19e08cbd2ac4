# The study's steepest ascent for the glume-glume parameters (seed paper §3.2.2 (1),
# Table 5): half glumes (grain peeled) fill a cylinder that is lifted; the angle of repose
# is measured on the binary side view. Five groups A-E from (0.20, 0.85, 0.055) by
# (0.05, 0.05, 0.005), five repeats; Y = relative error to the measured 22.86 deg.
# Heavy: 1000 half glumes of 60 rigid spheres each; meant for a cluster (mpirun).
name: accumulation-steepest-ascent
rig: accumulation
specimen: {kind: half_glume, fidelity: coarse}
settings:
  method: cylinder
  specimens: 1000
  cylinder_radius_mm: 50
  cylinder_height_mm: 300
  settle_time_s: 0.5
  lift_speed_mm_s: 50
  rest_time_s: 1.0
  image: {pixel_mm: 0.5, lower_fraction: 0.2, upper_fraction: 0.8}
time: {rayleigh_fraction: 0.2}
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
  step: [0.05, 0.05, 0.005]
  points: 5
  labels: [A, B, C, D, E]
repeats: 5
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
study:
  source: Table 5
  responses: [22.11, 22.39, 23.69, 24.21, 24.93]
