name: threshing-workstation
seed: 1
time:
  duration_s: 0.5
  time_step_s: 2.5000000000000002e-06
  rayleigh_fraction: 0.20000000000000001
  force_time_step: false
gravity_m_s2: [0, 0, -9.8100000000000005]
materials:
  - name: glume
    density_kg_m3: 133.66952841906357
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 10000000
  - name: grain
    density_kg_m3: 1940.6601222341096
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 10000000
  - name: stem
    density_kg_m3: 374.99999999999994
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 267000000
  - name: rachis
    density_kg_m3: 500.00000000000006
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 267000000
  - name: steel
    density_kg_m3: 7850
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 79000000000
interactions:
  - materials: [glume, steel]
    restitution: 0.48682350717160472
    static_friction: 0.63060465376039798
    rolling_friction: 0.048000000000000001
  - materials: [glume, glume]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [glume, grain]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [glume, stem]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [glume, rachis]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [stem, steel]
    restitution: 0.48199999999999998
    static_friction: 0.27100000000000002
    rolling_friction: 0.092999999999999999
  - materials: [rachis, steel]
    restitution: 0.48199999999999998
    static_friction: 0.27100000000000002
    rolling_friction: 0.092999999999999999
  - materials: [stem, stem]
    restitution: 0.47899999999999998
    static_friction: 0.22700000000000001
    rolling_friction: 0.13600000000000001
  - materials: [stem, rachis]
    restitution: 0.47899999999999998
    static_friction: 0.22700000000000001
    rolling_friction: 0.13600000000000001
  - materials: [rachis, rachis]
    restitution: 0.47899999999999998
    static_friction: 0.22700000000000001
    rolling_friction: 0.13600000000000001
  - materials: [grain, steel]
    restitution: 0.5
    static_friction: 0.33100000000000002
    rolling_friction: 0.01
  - materials: [grain, grain]
    restitution: 0.5
    static_friction: 0.40000000000000002
    rolling_friction: 0.01
  - materials: [grain, stem]
    restitution: 0.5
    static_friction: 0.40000000000000002
    rolling_friction: 0.01
  - materials: [grain, rachis]
    restitution: 0.5
    static_friction: 0.40000000000000002
    rolling_friction: 0.01
  - materials: [steel, steel]
    restitution: 0.5
    static_friction: 0.29999999999999999
    rolling_friction: 0
contact:
  normal_model: hertz_mindlin
  characteristic_velocity_m_s: 1
  rolling_model: standard
  rolling_damping_ratio: 0.29999999999999999
  member_damping: shared
neighbour:
  skin_m: 0.001
  prune_fraction: 0.25
walls:
  []
particles:
  []
bond_types:
  - name: stem
    normal_stiffness_per_area_n_m3: 625000000
    shear_stiffness_per_area_n_m3: 312500000
    critical_normal_stress_pa: 21200000
    critical_shear_stress_pa: 4910000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: rachis
    normal_stiffness_per_area_n_m3: 625000000
    shear_stiffness_per_area_n_m3: 312500000
    critical_normal_stress_pa: 21200000
    critical_shear_stress_pa: 4910000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: stem_rachis
    normal_stiffness_per_area_n_m3: 625000000
    shear_stiffness_per_area_n_m3: 312500000
    critical_normal_stress_pa: 21200000
    critical_shear_stress_pa: 4910000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: glume_rachis
    normal_stiffness_per_area_n_m3: 312500000
    shear_stiffness_per_area_n_m3: 156250000
    critical_normal_stress_pa: 2000000
    critical_shear_stress_pa: 2000000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: half_glume_half_glume
    normal_stiffness_per_area_n_m3: 312500000
    shear_stiffness_per_area_n_m3: 156250000
    critical_normal_stress_pa: 99142.706890319576
    critical_shear_stress_pa: 99142.706890319576
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: glume_grain
    normal_stiffness_per_area_n_m3: 312500000
    shear_stiffness_per_area_n_m3: 156250000
    critical_normal_stress_pa: 500000
    critical_shear_stress_pa: 500000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: grain_internal
    normal_stiffness_per_area_n_m3: 625000000
    shear_stiffness_per_area_n_m3: 312500000
    critical_normal_stress_pa: 4880000
    critical_shear_stress_pa: 4880000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
  - name: glume_internal
    normal_stiffness_per_area_n_m3: 312500000
    shear_stiffness_per_area_n_m3: 156250000
    critical_normal_stress_pa: 5000000
    critical_shear_stress_pa: 5000000
    bonded_disk_scale: 1
    damping_ratio: 0
    break_criterion: potyondy_cundall
plants:
  []
factories:
  []
threshing:
  material: steel
  drum:
    tip_diameter_m: 0.57599999999999996
    length_m: 1.28
    speed_rpm: 500
    tooth_columns: 6
    teeth_per_column: 10
    tooth_height_m: 0.050000000000000003
    tooth_width_m: 0.040000000000000001
    tooth_thickness_m: 0.0060000000000000001
    tooth_axial_spacing_m: 0.12
    tooth_column_stagger_m: 0.059999999999999998
    segments: 96
  concave:
    clearance_m: 0.02
    start_deg: 210
    wrap_deg: 120
    bar_width_m: 0.0080000000000000002
    bar_depth_m: 0.012
    bar_gap_m: 0.012
    wire_thickness_m: 0.0040000000000000001
    wire_pitch_m: 0.040000000000000001
  cover:
    clearance_m: 0.02
    start_deg: 15
    end_deg: 180
  chute:
    length_m: 0.45000000000000001
  receiver:
    bins: 8
    depth_m: 0.29999999999999999
  stl_scale: 1
  feed:
    plant:
      fidelity: coarse
      grain_model: rigid
      glume_model: rigid
      thousand_grain_mass_g: 48.5
    plants: 20
    feed_rate_kg_s: 12
    speed_m_s: 8
    start_s: 0
    orientation: aligned
    cone_angle_deg: 10
  track_interval_s: 0.00020000000000000001
  stop_when_clear: true
  track:
    []
output:
  interval_s: 0.0050000000000000001
  vtk: false
  probes: []
  progress_interval_s: 5
  checkpoint_every: 0
divergence:
  max_overlap_fraction: 2
