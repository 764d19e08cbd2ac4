# The seam strength calibrated on twenty plants (issue #21): the glume-glume seam bond strength
# (half_glume_half_glume, the study's only threshing parameter it fits) swept on the 20-plant
# bench of scenarios/study/threshing-20-plants.yaml (threshing-workstation.yaml at 600 r/min,
# the chain's glume-steel values, 20 plants, 560 grains, each run to the study's 0.5 s) and
# fitted to the bench's 8.25 %, as the 3-plant campaign (threshing-glume-bond.yaml) did with one
# run per strength. The bench value is read as the calibration target: the study validated
# against it, flail calibrates to it.
#
# Reduced: three strengths, five seeds each, and a straight line in log10 of the strength
# through their pooled rates (a run takes 45-115 min on a core, two at a time on the 2 cores).
# The first level, 86 989 Pa (the 3-plant calibration), reuses seeds 1-5 of the 600 r/min
# campaign (its runs/p001_r1 to _r5: the same run, point, seed and values); the second,
# 100 kPa, is where the 3-plant campaign's logistic, shifted to the 20-plant rate at 87 kPa
# (4.35 %), puts 8.25 %; the third, 95 126.5 Pa, is where the straight line through the first
# two levels' seeds 1 and 2 put 8.25 %: it verifies that value with the same seeds. More levels
# and a logistic fit are for a bigger machine (more `levels`, appended, resume from these runs).
#
# Run to the end (seeds 1 and 2 on 2026-12-24, seeds 3 to 5 on 2026-12-25;
# docs/results/study/threshing-20-plants-seam, docs/study.md 3.5), pooled over runs and plants:
# 3.82 % (2.39-5.25 %) at 86 989 Pa, 8.86 % (6.29-11.64 %) at 100 kPa and 6.32 % (3.79-8.96 %)
# at 95 126.5 Pa. The verification level's five seeds read 9.29, 5.36, 2.14, 8.04 and 6.79 %:
# the bench's 8.25 % lies inside its 95 % interval, and its pooled rate is 23 % below it (the
# study's EDEM read 7.89 %). The line through the three point means (R^2 0.973) gives 8.25 % at
# 99.1 kPa. The third level and seeds 3 to 5 were appended (the points keep their numbers, so
# the runs before resume). To reuse the first level's runs, put this file as campaign.yaml,
# docs/results/study/threshing-20-plants/scenario.yaml and its runs/p001_r1 to runs/p001_r5
# into the output folder first; then
#
#   flail calibrate scenarios/study/threshing-20-plants-seam.yaml --out runs/threshing-20-plants-seam --jobs 2
name: study-threshing-20-plants-seam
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
design: {type: levels, levels: [86989.1180750098, 1.0e5, 95126.5]}
repeats: 5
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
analysis: {fit_model: polynomial, fit_degree: 1, fit_scale: log}
verification: {enabled: false}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
