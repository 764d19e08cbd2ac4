# Calibrates the glume-glume bond strength the study does not publish (bond type
# half_glume_half_glume: its critical normal and shear stress, set together) against the
# bench's non-threshing rate, 8.25 % at 12 kg/s and 600 r/min (seed paper §4), then runs the
# calibrated strength at 500, 600 and 700 r/min and reports the relative error at 600 r/min
# beside the study's 4.36 % (docs/calibration.md §8).
#
#   flail calibrate scenarios/threshing/calibrate-glume-bond.yaml --out runs/cal/glume-bond --jobs 6
#
# The bench: workstation.yaml as shipped (6 coarse plants with rigid grains, 21 942 spheres,
# 0.08 s at 600 r/min: the plants reach the drum after about 15 ms and make a first pass over
# the concave); the non-threshing rate is measured at the end of each run. 6 strengths + 3
# drum speeds at the calibrated strength = 9 runs. One run is about 4.7e9 particle-steps
# (212 759 steps at 20 % of the Rayleigh step): about half an hour on 2 idle cores; with
# `threads: 2` and --jobs 6 on a 16-core workstation the 6 design runs go in parallel, then
# the 3 speeds: about 1.5 h in all. The workstation scenario runs to its end since the time
# step fix (docs/threshing.md, "Measured runs"); a run that diverges anyway is reported
# `diverged` and left out of the fit.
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
# Half decades from 10 kPa to 3.2 MPa. The rate rises from few unthreshed grains (weak seams)
# towards 100 % (seams no tooth breaks); one plant over 30 ms steps from 0 % at 30 kPa to
# 79 % at 100 kPa at the first tooth contacts (docs/calibration.md §8.6), a longer run breaks
# more seams, so the range reaches above the plant's placeholder 1 MPa.
design: {type: levels, levels: [1.0e4, 3.16e4, 1.0e5, 3.16e5, 1.0e6, 3.16e6]}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
# A monotone rate over a log-spaced strength: a quadratic in log10(strength). If 8.25 % lies
# outside the swept rates the report says so and calibrates nothing: widen the levels.
analysis: {fit_degree: 2, fit_scale: log}
verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
