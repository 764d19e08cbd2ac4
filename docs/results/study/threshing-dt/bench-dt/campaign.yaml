# Time-step study of the threshing bench (issue #20: "the non-threshing rate and the grain fates
# at the chosen step equal those at a step four times smaller within the run-to-run scatter").
# The study chain's bench (scenarios/study/threshing-glume-bond.yaml: 3 coarse plants of
# threshing-workstation.yaml at 600 r/min, the glume-steel values the chain calibrated, the seam
# strength it calibrated, 86 989 Pa) at the study's step, 2.5e-6 s, ten seeds. Its twin
# bench-dt4.yaml differs only in settings.time_step_s (6.25e-7 s); docs/study.md §2 compares
# the two means with their scatter.
#
#   flail calibrate scenarios/study/threshing-dt/bench-dt.yaml --out runs/threshing-dt/bench-dt --jobs 2
name: study-threshing-bench-dt
rig: threshing
settings:
  scenario: ../threshing-workstation.yaml
  duration_s: 0.5
  plants: 3
  drum_speed_rpm: 600
  time_step_s: 2.5e-6
  threads: 1
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
design: {type: points, points: [[86989.1180750098]]}
repeats: 10
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
verification: {enabled: false}
