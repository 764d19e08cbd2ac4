# CI variant of calibrate-glume-bond.yaml (docs/calibration.md §8): the same campaign on the
# CI threshing scenario (1 coarse plant) for 0.2 ms, 4 levels, 1 repeat, the speed sweep
# 500/600/700 r/min: 7 threshing runs, about 30 s on 2 cores. In 0.2 ms the plant is still
# on its way to the drum and touches nothing, so a zero-strength seam (level 0: it breaks at
# its first pass) gives a non-threshing rate of 0 % and every positive strength 100 %: the
# two known limits of tests/thresh (ThreshingAccounting). The fit through them crosses the
# target near the low end, the verification there gives 100 % again: a test of the machinery
# (factor -> bonds, rig -> run folder -> outputs, fit -> inverse -> verification -> sweep ->
# report), not a calibration. tests/calib: CiThreshingCampaign.
name: calibrate-glume-bond-ci
rig: threshing
settings:
  scenario: ci.yaml           # relative to this file
  duration_s: 0.0002
  plants: 1
  drum_speed_rpm: 600
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
design: {type: levels, levels: [0, 1.0e6, 2.0e6, 3.0e6]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
analysis: {fit_degree: 2, fit_scale: linear}
verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
