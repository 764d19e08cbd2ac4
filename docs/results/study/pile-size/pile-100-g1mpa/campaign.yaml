# Stiffness study of the pile (issue #20: "show that the results do not depend on it over the
# range considered, an order of magnitude either side"): pile-100.yaml (100 coarse half glumes,
# cylinder of radius 10 mm, flail's CCD optimum, seeds 1-5: the same fills) with the glume's
# shear modulus 1.0e6 Pa, a tenth of the chosen 10 MPa, at the study's step. docs/study.md §2
# compares it with pile-100.yaml (10 MPa).
#
#   flail calibrate scenarios/study/pile-size/pile-100-g1mpa.yaml --out runs/pile-size/pile-100-g1mpa --jobs 2
name: study-pile-size-100-g1mpa
rig: accumulation
specimen: {kind: half_glume, fidelity: coarse}
settings:
  method: cylinder
  specimens: 100
  cylinder_radius_mm: 10
  cylinder_height_mm: 300
  fill: members
  phases: adaptive
  settle_time_s: 1.5
  lift_speed_mm_s: 50
  rest_time_s: 1.5
  image: {pixel_mm: 0.5, lower_fraction: 0.2, upper_fraction: 0.8}
time: {time_step_s: 2.5e-6}
contact: {member_damping: shared}
divergence: {max_overlap_fraction: 1.0}
materials:
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e6}
interactions:
  - {materials: [glume, steel], restitution: 0.4868, static_friction: 0.6306, rolling_friction: 0.048}
  - {materials: [glume, glume], restitution: 0.2641, static_friction: 1.043, rolling_friction: 0.0613}
factors:
  - {name: X1_restitution, parameter: restitution, pairs: [[glume, glume]]}
  - {name: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]]}
  - {name: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]]}
design:
  type: points
  points: [[0.2641, 1.043, 0.0613]]
repeats: 5
seed: 1
response: repose_angle_deg
target: {value: 22.86, quantity: glume_glume_repose_angle}
