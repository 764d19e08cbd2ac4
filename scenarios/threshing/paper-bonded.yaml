# paper.yaml's run with flail's earlier plant model (kept for comparison; docs/results/paper-scale
# measured it): 100 full-fidelity plants (15 977 spheres each, 1.6 million in all) with bonded
# glumes and grains (44 200 bonds per plant) fed at 12 kg/s and 8 m/s, drum at 600 r/min, 0.5 s. It will not run
# in CI or on a 2-core machine in reasonable time: `flail run` prints its size and, after
# the first steps, the estimated wall time. Time step: the study's 2.5e-6 s exceeds the
# Rayleigh step of the full-fidelity glume spheres at the glume stiffness needed to keep
# tooth impacts from crushing them (1.3e-6 s at 100 MPa), so the step is 20 % of Rayleigh
# (docs/threshing.md, "Time step").
name: threshing-paper-bonded
seed: 1
time: {duration_s: 0.5, rayleigh_fraction: 0.2}
neighbour: {skin_m: 0.001}
divergence: {max_overlap_fraction: 2.0}
# Organ stiffness: at the plant's defaults (glume 10 MPa, a placeholder; grain 20 MPa) a tooth
# at 18 m/s meeting the 8 m/s feed crushes glume spheres between grain and tooth by more than
# their radius (measured: stopped at t = 5.4 ms). Glume and grain at 100 MPa keep overlaps
# below a radius. Time step 20 % of the Rayleigh step: a light glume sphere pressed between
# two hard parts at overlaps of half to one radius is unstable above 29-35 % (the
# contact's own stable step, docs/threshing.md "Time step"); at 35 % the workstation run
# stopped at 32 and 48 ms with a runaway overlap, at 20 % it runs to the end. The densities stay the plant's.
materials:
  - {name: glume, poisson_ratio: 0.3, shear_modulus_pa: 1.0e8}
  - {name: grain, poisson_ratio: 0.3, shear_modulus_pa: 1.0e8}
threshing:
  material: steel                     # Q235 (the plant's steel)
  track_interval_s: 0.0005            # velocity traces (tracked.csv) 10 times per output
  drum: {tip_diameter_m: 0.576, length_m: 1.28, speed_rpm: 600, tooth_columns: 6, teeth_per_column: 10,
         tooth_height_m: 0.05, tooth_width_m: 0.04, tooth_thickness_m: 0.006, tooth_axial_spacing_m: 0.12,
         tooth_column_stagger_m: 0.06}
  concave: {clearance_m: 0.02, start_deg: 210, wrap_deg: 120, bar_width_m: 0.008, bar_depth_m: 0.012,
            bar_gap_m: 0.012, wire_thickness_m: 0.004, wire_pitch_m: 0.04}
  cover: {clearance_m: 0.02, start_deg: 15, end_deg: 180}
  receiver: {bins: 8, depth_m: 0.3}
  feed:
    plant: {fidelity: full, grain_model: bonded}
    plants: 100
    feed_rate_kg_s: 12
    speed_m_s: 8
    orientation: aligned
# Bond types: the plant's defaults (docs/plant.md §4; strengths are placeholders to
# calibrate, the study does not publish them) with the stiffness per area lowered 16 times,
# so that the bonds' critical time step stays well above the contact one (physics.md §3.10).
# half_glume_half_glume is the bond whose survival means "not threshed": its strength is
# the quantity scenarios/threshing/calibrate-glume-bond.yaml calibrates. It stays the 1 MPa
# placeholder here: the 63.3 kPa (6.33e4 Pa) of workstation.yaml was calibrated on coarse
# rigid half glumes (calibrate-glume-bond-reduced.yaml, docs/calibration.md §8.10), whose
# seam bonds have a bonded disk of 0.48 mm radius; a full plant's are 0.22 mm
# (a fifth of the area), so the same stress is a fifth of the force, and the strength must be
# calibrated at this fidelity (settings: scenario: paper.yaml in a copy of the campaign).
bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: stem_rachis, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 2.12e7, critical_shear_stress_pa: 4.91e6, bonded_disk_scale: 1}
  - {name: glume_rachis, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 2.0e6, critical_shear_stress_pa: 2.0e6, bonded_disk_scale: 1}
  - {name: half_glume_half_glume, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 1.0e6, critical_shear_stress_pa: 1.0e6, bonded_disk_scale: 1}
  - {name: glume_grain, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e5, critical_shear_stress_pa: 5.0e5, bonded_disk_scale: 1}
  - {name: grain_internal, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: 4.88e6, critical_shear_stress_pa: 4.88e6, bonded_disk_scale: 1}
  - {name: glume_internal, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: 5.0e6, critical_shear_stress_pa: 5.0e6, bonded_disk_scale: 1}
output: {interval_s: 0.005, vtk: true, checkpoint_every: 4}
