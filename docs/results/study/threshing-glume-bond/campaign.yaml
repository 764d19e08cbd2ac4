# Written by flail study: the campaign file with these values fed from the steps before it:
#   restitution glume-steel = 0.4868235071716047 (factor x1_restitution)
#   static_friction glume-steel = 0.630604653760398 (factor x2_static_friction)
name: study-threshing-glume-bond
rig: threshing
settings:
  scenario: threshing-workstation.yaml
  duration_s: 0.5
  plants: 3
  drum_speed_rpm: 600
  threads: 1
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
design: {type: levels, levels: [5.0e4, 7.0e4, 1.0e5, 1.4e5, 2.0e5, 2.8e5]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
analysis: {fit_model: logistic, fit_scale: log}
verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
