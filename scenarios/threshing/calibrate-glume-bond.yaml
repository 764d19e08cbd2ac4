# Calibrates the glume-glume bond strength the study does not publish (bond type
# half_glume_half_glume: its critical normal and shear stress, set together) against the
# bench's non-threshing rate, 8.25 % at 12 kg/s and 600 r/min (seed paper §4), then runs the
# calibrated strength at 500, 600 and 700 r/min and reports the relative error at 600 r/min
# beside the study's 4.36 % (docs/calibration.md §8).
#
#   flail calibrate scenarios/threshing/calibrate-glume-bond.yaml --out runs/cal/glume-bond --jobs 6
#
# The bench: workstation.yaml as shipped (20 coarse plants with rigid grains and half glumes,
# 73 140 spheres, 0.05 s at 600 r/min: the plants reach the drum after about 10 ms and make a
# first pass over the concave); the non-threshing rate is measured at the end of each run.
# 8 strengths + 3 drum speeds x 3 repeats at the calibrated strength = 17 runs. One run is
# about 4.8e9 particle-steps (65 905 steps at 40 % of the Rayleigh step): 6 min 5 s on 2
# cores (measured), so about 1 h 45 min for the campaign on 2 cores (estimated: 17 x that
# run; the campaign has not been run); with `threads: 2` and --jobs 8 on a 16-core
# workstation the 8 design runs go in parallel, then the 9 verification runs (time not
# measured). A run that diverges is reported `diverged` and left out
# of the fit.
# More plants or a longer run (settings: plants, duration_s) bring the rate closer to the
# bench's 100 plants threshed to the end; more repeats (the study: 5) give its spread.
name: calibrate-glume-bond
rig: threshing
settings:
  scenario: workstation.yaml  # relative to this file
  drum_speed_rpm: 600         # the bench's speed (the scenario's too)
  threads: 2                  # OpenMP threads per run; --jobs runs at once
factors:
  - {name: seam_strength_pa, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
# Around the step of the reduced bench (calibrate-glume-bond-reduced.yaml, docs/calibration.md
# §8.10: 1.8 % at 45 kPa, 44 % at 100 kPa on 3 plants); 20 plants load the seams more often,
# so the step may move up: 8.25 % must lie inside the swept rates, else the report says so
# and calibrates nothing (widen the levels).
design: {type: levels, levels: [2.0e4, 3.0e4, 4.5e4, 6.5e4, 1.0e5, 1.5e5, 2.2e5, 4.0e5]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
# The rate is the fraction of grains whose peak seam stress stayed below the strength: a
# logistic curve from 0 to 100 % over log10 of the strength (docs/calibration.md §8.3).
analysis: {fit_model: logistic, fit_scale: log}
verification: {repeats: 3, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
