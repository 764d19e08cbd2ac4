# The study's threshing bench with flail's study model (docs/study.md): the tangential
# threshing device of workstation.yaml at 600 r/min, 20 coarse plants (rigid grains and rigid
# half glumes) fed at 12 kg/s and 8 m/s, glume and grain at G = 10 MPa (the plant's
# defaults), the study's time step 2.5e-6 s, contact damping shared between a rigid body's
# members (contact.member_damping: shared; with contact_point damping this step diverges at
# the first tooth impacts, docs/study.md §2). The run ends when the crop has passed the drum
# (threshing.stop_when_clear: every plant fed and no grain left in the drum at an output), at
# the latest at 0.5 s; the non-threshing rate is then final, not a first-pass reading.
# The seam strength (half_glume_half_glume) is the one the study chain calibrates
# (scenarios/study/threshing-glume-bond.yaml, docs/results/study/); 1e5 Pa here is a start.
#
#   flail run scenarios/study/threshing-workstation.yaml --out runs/threshing-study
name: threshing-workstation
seed: 1
time: {duration_s: 0.5, time_step_s: 2.5e-6}
neighbour: {skin_m: 0.001}
divergence: {max_overlap_fraction: 2.0}
# Organ stiffness G = 10 MPa for glume and grain: with shared member damping the 3-plant bench
# at 2.5e-6 s keeps its largest overlap at 0.49-0.52 of a radius for dt = 2.5e-6, 1.25e-6 and
# 6.25e-7 s (converged); G = 100 MPa needs dt <= 1.25e-6 s (docs/study.md §2). Overlaps up to
# two radii are tolerated before the run stops as diverged. The densities stay the plant's.
materials:
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
  - {name: grain, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
contact: {member_damping: shared}
threshing:
  material: steel                     # Q235 (the plant's steel)
  stop_when_clear: true
  track_interval_s: 0.0002            # velocity traces (tracked.csv) 10 times per output
  drum: {tip_diameter_m: 0.576, length_m: 1.28, speed_rpm: 600, tooth_columns: 6, teeth_per_column: 10,
         tooth_height_m: 0.05, tooth_width_m: 0.04, tooth_thickness_m: 0.006, tooth_axial_spacing_m: 0.12,
         tooth_column_stagger_m: 0.06}
  concave: {clearance_m: 0.02, start_deg: 210, wrap_deg: 120, bar_width_m: 0.008, bar_depth_m: 0.012,
            bar_gap_m: 0.012, wire_thickness_m: 0.004, wire_pitch_m: 0.04}
  cover: {clearance_m: 0.02, start_deg: 15, end_deg: 180}
  receiver: {bins: 8, depth_m: 0.3}
  feed:
    plant: {fidelity: coarse, grain_model: rigid, glume_model: rigid}
    plants: 20
    feed_rate_kg_s: 12
    speed_m_s: 8
    orientation: aligned
# Bond types: the plant's defaults (docs/plant.md §4; strengths are placeholders to
# calibrate, the study does not publish them) with the stiffness per area lowered 16 times,
# so that the bonds' critical time step stays well above the contact one (physics.md §3.10).
# half_glume_half_glume is the bond whose survival means "not threshed" (its strength is the
# study chain's calibrated one, see the top).
bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: stem_rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: glume_rachis, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 2.0e6, critical_shear_stress_pa: 2.0e6, bonded_disk_scale: 1}
  - {name: half_glume_half_glume, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 1.0e5, critical_shear_stress_pa: 1.0e5, bonded_disk_scale: 1}
  - {name: glume_grain, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e5, critical_shear_stress_pa: 5.0e5, bonded_disk_scale: 1}
  - {name: grain_internal, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 4.88e6, critical_shear_stress_pa: 4.88e6, bonded_disk_scale: 1}
  - {name: glume_internal, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e6, critical_shear_stress_pa: 5.0e6, bonded_disk_scale: 1}
output: {interval_s: 0.005, vtk: true, checkpoint_every: 5}
