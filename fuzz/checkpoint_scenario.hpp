#pragma once
// The scenario whose checkpoints the checkpoint harness reads: bonded beads in a box, inside
// a rotating drum (a mesh wall), so a checkpoint holds bonds, wall and mesh contact lists and
// the neighbour list with its history. No plant and no rigid body: under the sanitizers a
// plant takes half a minute to build and a rigid body's mass properties a second for each
// fresh simulation, so factories' copies and rigid bodies are not in these checkpoints
// (docs/robustness.md).
namespace flail::fuzz {

inline constexpr const char* checkpoint_scenario = R"(name: fuzz-checkpoint
seed: 2
time: {duration_s: 0.01, rayleigh_fraction: 0.2}
materials:
  - {name: glass, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}
  - {materials: [glass, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}
walls:
  - {name: bin, type: box, material: steel, min_m: [-0.008, -0.008, -0.008], max_m: [0.008, 0.008, 0.008]}
  - name: drum
    type: mesh
    material: steel
    primitive: {shape: cylinder, base_m: [0, -0.01, 0], axis: [0, 1, 0], radius_m: 0.012, length_m: 0.02, segments: 24, closed: true, inward: true}
    motion:
      - {type: rotation, axis_point_m: [0, 0, 0], axis: [0, 1, 0], speed_rpm: 60}
particles:
  - name: beads
    material: glass
    fill: lattice
    count: 16
    contact_radius_scale: 1.2
    radius: {distribution: fixed, value_m: 0.001}
    region: {type: box, min_m: [-0.008, -0.008, -0.008], max_m: [0.008, 0.008, 0]}
    velocity_m_s: [0, 0, -0.5]
bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 1e10, shear_stiffness_per_area_n_m3: 5e9, critical_normal_stress_pa: 6e4,
     critical_shear_stress_pa: 6e4, bonded_disk_scale: 0.5, break_criterion: edem_compatible}
bonds: {type: stem}
output: {interval_s: 2.0e-5, vtk: false, checkpoint_every: 0}
)";

}  // namespace flail::fuzz
