# The full scale's pile (issues #20, #21): 1 000 coarse half glumes in a Q235 cylinder of
# radius 20 mm (scenarios/study/full/accumulation-ccd.yaml's rig), the same procedure as
# pile-100.yaml and pile-200.yaml, at flail's CCD optimum for the glume-glume parameters
# (docs/results/study/accumulation-ccd: 0.2641, 1.043, 0.0613), five repeats (own seeds).
# It measures how long one pile of the study's size takes on 2 cores and how much the angle
# scatters at that size; docs/study.md §3.4 compares it with the 100- and 200-glume piles.
#
#   flail calibrate scenarios/study/pile-size/pile-1000.yaml --out runs/pile-size/pile-1000 --jobs 2
name: study-pile-size-1000
rig: accumulation
specimen: {kind: half_glume, fidelity: coarse}
settings:
  method: cylinder
  specimens: 1000
  cylinder_radius_mm: 20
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
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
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
