# Threshing at the scale of the study (§4) with the study's model: 100 full-fidelity plants
# (15 977 spheres each, 1.6 million in all; every grain and every half glume one rigid
# multi-sphere body, as the study's EDEM particles; 464 bonds per plant join the organs) fed at
# 12 kg/s and 8 m/s into the tangential drum at 600 r/min, the study's time step 2.5e-6 s, at
# most 0.5 s, ending when the crop has passed the drum (threshing.stop_when_clear).
#
# The model is the study chain's (docs/study.md), the one its 20-plant bench ran
# (scenarios/study/threshing-workstation.yaml, threshing-20-plants.yaml), at full fidelity:
# glume and grain at G = 10 MPa, contact damping shared between a body's members, the
# glume-steel contact the chain calibrated (bounce and inclined-plate campaigns,
# docs/results/study/), the glume-glume seam strength it calibrated against the bench's
# 8.25 % (86 989 Pa, docs/results/study/threshing-glume-bond). The step is 61 % of the
# Rayleigh step of rigid members with their bodies' mass (4.07e-6 s); no stiffness is raised.
#
# The glume's bonds (rachis, seam, grain) keep the bonded disk of the calibrated coarse glume,
# radius 0.4833 mm (bonded_disk_radius_m): a full plant's glume spheres are 0.2237 mm, and with
# disks of their own radius the same stresses would be a fifth of the force (the seam would not
# be the seam that was calibrated). Per plant the bonds are the same 464 at either fidelity.
#
#   flail run scenarios/threshing/paper.yaml --out runs/paper --threads 2
#
# The earlier paper-scale scenario, with bonded glumes and grains (44 200 bonds per plant, G =
# 100 MPa, 20 % of the Rayleigh step), is paper-bonded.yaml; docs/results/paper-scale holds
# what it measured.
name: threshing-paper
seed: 1
time: {duration_s: 0.5, time_step_s: 2.5e-6}
neighbour: {skin_m: 0.001}
divergence: {max_overlap_fraction: 2.0}
materials:
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
  - {name: grain, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
contact: {member_damping: shared}
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
threshing:
  material: steel                     # Q235 (the plant's steel)
  stop_when_clear: true
  track_interval_s: 0.0005            # velocity traces (tracked.csv) 10 times per output
  drum: {tip_diameter_m: 0.576, length_m: 1.28, speed_rpm: 600, tooth_columns: 6, teeth_per_column: 10,
         tooth_height_m: 0.05, tooth_width_m: 0.04, tooth_thickness_m: 0.006, tooth_axial_spacing_m: 0.12,
         tooth_column_stagger_m: 0.06}
  concave: {clearance_m: 0.02, start_deg: 210, wrap_deg: 120, bar_width_m: 0.008, bar_depth_m: 0.012,
            bar_gap_m: 0.012, wire_thickness_m: 0.004, wire_pitch_m: 0.04}
  cover: {clearance_m: 0.02, start_deg: 15, end_deg: 180}
  receiver: {bins: 8, depth_m: 0.3}
  feed:
    plant: {fidelity: full, grain_model: rigid, glume_model: rigid}
    plants: 100
    feed_rate_kg_s: 12
    speed_m_s: 8
    orientation: aligned
bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: stem_rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: glume_rachis, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 2.0e6, critical_shear_stress_pa: 2.0e6, bonded_disk_radius_m: 0.0004833011465755714}
  - {name: half_glume_half_glume, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 86989.1180750098, critical_shear_stress_pa: 86989.1180750098, bonded_disk_radius_m: 0.0004833011465755714}
  - {name: glume_grain, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e5, critical_shear_stress_pa: 5.0e5, bonded_disk_radius_m: 0.0004833011465755714}
  - {name: grain_internal, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 4.88e6, critical_shear_stress_pa: 4.88e6, bonded_disk_scale: 1}
  - {name: glume_internal, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e6, critical_shear_stress_pa: 5.0e6, bonded_disk_scale: 1}
output: {interval_s: 0.005, vtk: true, checkpoint_every: 1}
