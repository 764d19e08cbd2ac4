# The glume-glume bond-strength campaign of calibrate-glume-bond.yaml on a bench small enough
# for 2 cores: 3 coarse plants (84 grains) of workstation.yaml for 0.05 s instead of 6 for
# 0.08 s. Calibrates the seam strength (bond type half_glume_half_glume, critical normal and
# shear stress set together) for which the non-threshing rate at 600 r/min is the bench's
# 8.25 % (seed paper §4), then runs that strength at 500, 600 and 700 r/min and reports the
# relative error at 600 r/min beside the study's 4.36 % (docs/calibration.md §8.7: the
# measured result).
#
#   flail calibrate scenarios/threshing/calibrate-glume-bond-reduced.yaml --out runs/cal/glume-bond-reduced --jobs 2
#
# 6 strengths + 3 speeds x 2 repeats = 12 runs of about 10-12 min each on one core
# (10 971 spheres, 132 975 steps of 3.76e-7 s: 1.46e9 particle-steps at 2.0-2.4e6 per second,
# measured); with --jobs 2 on 2 cores about 1 h 40 min in all.
# The calibrated strength belongs to this bench: the rate is read at 0.05 s, after the
# plants' first pass along the concave, with 84 grains (one grain is 1.2 %). The full
# workstation bench (calibrate-glume-bond.yaml) and the paper's 100 plants for 0.5 s break
# more seams per grain and so calibrate a higher strength.
name: calibrate-glume-bond-reduced
rig: threshing
settings:
  scenario: workstation.yaml  # relative to this file
  duration_s: 0.05
  plants: 3
  drum_speed_rpm: 600         # the bench's speed (the scenario's too)
  threads: 1                  # one thread per run, --jobs runs at once
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
# Around the step the one-plant runs show (docs/calibration.md §8.6): 0 % at 30 kPa, most
# seams intact at 100 kPa at the first tooth contacts.
design: {type: levels, levels: [3.0e4, 4.5e4, 6.5e4, 1.0e5, 1.5e5, 2.2e5]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
# The rate is the fraction of grains whose peak seam stress stayed below the strength: a
# logistic curve from 0 to 100 % over log10 of the strength (a quadratic cannot follow its
# foot and its plateau at once).
analysis: {fit_model: logistic, fit_scale: log}
verification: {repeats: 2, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
