# The study's threshing verification (seed paper §4) with flail's study model: the seam
# strength of the half glumes (bond type half_glume_half_glume, critical normal and shear
# stress set together; the study does not publish a glume bond strength) calibrated so that
# the non-threshing rate at 600 r/min is the bench's 8.25 %, then that strength run at 500,
# 600 and 700 r/min. The rate is read after the crop has passed the drum
# (threshing.stop_when_clear in the scenario: every plant fed and no grain left in the drum),
# not after a first pass. Reduced scale (docs/study.md §4): 3 coarse plants instead of the
# bench's continuous 12 kg/s feed (20 plants in the full scenario); one grain is 1.2 %.
#
#   flail calibrate scenarios/study/threshing-glume-bond.yaml --out runs/study/threshing-glume-bond --jobs 2
name: study-threshing-glume-bond
rig: threshing
settings:
  scenario: threshing-workstation.yaml  # relative to this file
  duration_s: 0.5                       # at the latest; the runs end when the crop has passed
  plants: 3
  drum_speed_rpm: 600
  threads: 1
# The glume-steel contact: the study chain feeds its calibrated values into it
# (scenarios/study/study.yaml); the values here are the study's. The glume-glume contact stays
# the study's calibrated one (0.232, 0.966, 0.059: the plant's default): flail's reduced
# accumulation piles stand steeper than the study's at every CCD point (docs/study.md §3.4), so
# their optimum is not fed into the drum.
interactions:
  - {materials: [glume, steel], restitution: 0.488, static_friction: 0.625, rolling_friction: 0.048}
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
# Log-spaced over the climb measured with this model (63 kPa: every seam broke; 200 kPa: 87 %
# unthreshed; docs/study.md §3.5), one seed per level and per speed (reduced scale; the full
# file: three).
design: {type: levels, levels: [5.0e4, 7.0e4, 1.0e5, 1.4e5, 2.0e5, 2.8e5]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
analysis: {fit_model: logistic, fit_scale: log}
verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
