# The drum-speed response at the seam strength calibrated on twenty plants (issue #21: "verify at
# 600 r/min and report 500 and 700 r/min"): scenarios/study/threshing-20-plants.yaml's bench
# (threshing-workstation.yaml, the chain's glume-steel values, 20 plants, each run to the study's
# 0.5 s) with the seam strength that threshing-20-plants-seam.yaml's five seeds put at the bench's
# 8.25 % (99 142.7 Pa, the line in log10 strength through its three levels), at 500 and 700 r/min.
# threshing-20-plants-speeds.yaml has the same speeds at the 3-plant calibration (86 989 Pa).
#
# Reduced: two seeds per speed (seeds 1 and 2: the plants of every other 20-plant campaign's
# seeds 1 and 2; a run takes 50-80 min on a core, the two of a seed side by side on the 2 cores).
# The issue's five seeds are a matter of `repeats: 5` on a bigger machine (these runs resume).
#
# Run to the end on 2026-12-25 (binary of commit 89f69f7; docs/results/study/
# threshing-20-plants-calibrated, docs/study.md 3.5): seed 1 28.93 % at 500 r/min and 7.14 % at
# 700 r/min, seed 2 33.21 % and 3.04 %; pooled 31.07 % (95 % bootstrap over runs and plants
# 25.45-36.79 %) and 5.09 % (2.23-8.75 %). At 86 989 Pa the same seeds read 13.57 and 11.61 %
# at 500 r/min, 1.43 and 1.07 % at 700 r/min.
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
repeats: 2
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
verification: {enabled: false}
