# Regression: two coarse plants with rigid grains and rigid half glumes dropped on a plate
# (rigid multi-sphere bodies, bonds between them, mixed sphere sizes).
name: regression-rigid-plants
seed: 5
time: {duration_s: 1.0, rayleigh_fraction: 0.4}
walls:
  - {name: plate, type: plane, material: steel, point_m: [0, 0, -0.002], normal: [0, 0, 1]}
plants:
  - fidelity: coarse
    grain_model: rigid
    glume_model: rigid
    count: 2
    origin_m: [0, 0, 0]
    spacing_m: [0, 0.03, 0]
    velocity_m_s: [0, 0, -1.0]
output: {interval_s: 1.0, vtk: false, checkpoint_every: 0}
