# The drum-speed response on the 20-plant bench (issue #21: "verify at 600 r/min and report
# 500 and 700 r/min"): scenarios/study/threshing-20-plants.yaml (the chain's threshing bench
# with 20 plants, the 3-plant-calibrated seam strength 86 989 Pa) at 500 and 700 r/min. Three
# runs per speed (seeds 1, 2 and 3; seeds 1 and 2 are the plants of the 600 r/min campaign's
# two runs): a run takes 50 min on an idle core (the first seeds, run beside other work, 1.7 to
# 2.5 h); the issue's five repeats are a matter of `repeats: 5` on a bigger machine (the runs of
# seeds 1 to 3 are the same ones, so such a campaign resumes from these). Each run's 95 % interval
# over its 20 plants is its bootstrap (results.csv non_threshing_ci95_low_pct / _high_pct).
# docs/study.md §3.5 sets the three speeds side by side.
#
#   flail calibrate scenarios/study/threshing-20-plants-speeds.yaml --out runs/threshing-20-plants-speeds --jobs 2
name: study-threshing-20-plants-speeds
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
design: {type: points, points: [[86989.1180750098, 500], [86989.1180750098, 700]]}
repeats: 3
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
verification: {enabled: false}
