# The drum-speed response at the seam strength calibrated on twenty plants (issue #21: "verify at
# 600 r/min and report 500 and 700 r/min"): scenarios/study/threshing-20-plants.yaml's bench
# (threshing-workstation.yaml, the chain's glume-steel values, 20 plants, each run to the study's
# 0.5 s) with the seam strength that threshing-20-plants-seam.yaml's five seeds put at the bench's
# 8.25 % (99 142.7 Pa, the line in log10 strength through its three levels), at 500 and 700 r/min.
# threshing-20-plants-speeds.yaml has the same speeds at the 3-plant calibration (86 989 Pa).
#
# Reduced: one seed per speed (seed 1: the plants of every other 20-plant campaign's seed 1; a run
# takes about 50 min on a core, the two side by side on the 2 cores). The issue's five seeds are a
# matter of `repeats: 5` on a bigger machine (the seed-1 runs resume).
#
# Run to the end on 2026-12-25 (binary of commit 89f69f7; docs/results/study/
# threshing-20-plants-calibrated, docs/study.md 3.5): 28.93 % (95 % over plants 22.32-35.71 %)
# at 500 r/min and 7.14 % (3.75-10.89 %) at 700 r/min; at 86 989 Pa the same seed read 13.57 and
# 1.43 %, and at 600 r/min the seam campaign's seed 1 read 9.29 % at 95.1 kPa, 9.46 % at 100 kPa.
#
#   flail calibrate scenarios/study/threshing-20-plants-calibrated.yaml --out runs/threshing-20-plants-calibrated --jobs 2
name: study-threshing-20-plants-calibrated
rig: threshing
settings:
  scenario: threshing-workstation.yaml
  duration_s: 0.5
  plants: 20
  drum_speed_rpm: 600
  threads: 1
interactions:
  - {materials: [glume, steel], restitution: 0.48682350717160472, static_friction: 0.63060465376039798, rolling_friction: 0.048}
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
  - {name: drum_speed_rpm, parameter: drum_speed_rpm}
design: {type: points, points: [[99142.70689031958, 500], [99142.70689031958, 700]]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
verification: {enabled: false}
