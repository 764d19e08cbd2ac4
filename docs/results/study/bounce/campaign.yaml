# The study's restitution sweep (seed paper §3.1.1, Table 2, Figure 4) with flail's study
# model (docs/study.md): an intact full-fidelity glume with its grain (8 + 2 x 280 spheres,
# one rigid body) released flat, its centre of mass 100 mm above a Q235 plate, tilted by up
# to 2 degrees at random (a hand release), and dropped; the response is the largest height
# of its centre of mass above the plate after the first impact, the definition and release
# that reproduce the shape of Table 2 (docs/study.md §2: y = 96.75 e^2 + 2.7 mm; a random
# orientation turns much of the energy into spin and reads half of it). Five levels
# 0.40-0.60, five repeats, quadratic fit inverted for the measured 23.04 mm, five
# verification drops at the calibrated value.
name: study-bounce
rig: bounce
specimen: {kind: glume_with_grain, fidelity: full, spikelet: 0}
settings:
  drop_height_mm: 100
  drop_reference: centre_of_mass
  orientation: flat
  release_tilt_deg: 2
  plate_material: steel
time: {time_step_s: 2.5e-6}            # the study's step (docs/study.md §1)
contact: {member_damping: shared}
divergence: {max_overlap_fraction: 1.0}  # soft glume (G 10 MPa): a hard landing on one sphere presses it 0.3 R deep
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}   # Q235
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}   # density: the part's (keeps its mass)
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
response: com_height_mm
target: {value: 23.04, quantity: glume_steel_bounce_height}
analysis: {fit_degree: 2}
verification: {repeats: 5}
study:
  source: Table 2
  responses: [18.22, 22.83, 27.14, 31.96, 37.57]
  calibrated: [0.488]
  verification: 23.91
  verification_error_pct: 3.77
