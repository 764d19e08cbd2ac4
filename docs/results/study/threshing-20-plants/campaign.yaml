# Plant-count convergence of the non-threshing rate (issue #21): the study chain's threshing
# bench (scenarios/study/threshing-glume-bond.yaml: threshing-workstation.yaml at 600 r/min,
# the glume-steel values the chain calibrated) with 20 plants instead of 3, at the seam
# strength the chain calibrated on 3 plants (86 989 Pa, docs/results/study/
# threshing-glume-bond). Five seeds, as the issue asks (a run takes 40-70 min on a core; seeds
# 1 and 2 ran first, seeds 3 and then 4-5 were added by resuming the campaign with `repeats: 3`
# and `repeats: 5`, which keeps the runs it has): each run's 95 % interval over its 20 plants is its bootstrap
# (summary.json threshing.non_threshing_rate_ci95; results.csv non_threshing_ci95_low_pct /
# _high_pct), and the report's interval over runs and plants is the two-stage bootstrap of
# the five.
# docs/study.md §3.5 sets it beside the 3-plant rate.
#
#   flail calibrate scenarios/study/threshing-20-plants.yaml --out runs/threshing-20-plants --jobs 2
name: study-threshing-20-plants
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
design: {type: points, points: [[86989.1180750098]]}
repeats: 5
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
verification: {enabled: false}
