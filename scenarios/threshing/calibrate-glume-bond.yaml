# Calibrates the glume-glume bond strength the study does not publish (bond type
# half_glume_half_glume: its critical normal and shear stress, set together) against the
# bench's non-threshing rate, 8.25 % at 12 kg/s and 600 r/min (seed paper §4), then runs the
# calibrated strength at 500, 600 and 700 r/min and reports the relative error at 600 r/min
# beside the study's 4.36 % (docs/calibration.md §8).
#
#   flail calibrate scenarios/threshing/calibrate-glume-bond.yaml --out runs/cal/glume-bond --jobs 4
#
# The bench: workstation.yaml as shipped (6 coarse plants with rigid grains, 21 942 spheres,
# 0.08 s at 600 r/min: the plants reach the drum after about 15 ms and make a first pass over
# the concave); the non-threshing rate is measured at the end of each run. 5 strengths + 3
# drum speeds at the calibrated strength = 8 runs. One run is about 2.7e9 particle-steps: about 20 min on
# 2 cores at the measured 2.4e6 particle-steps/s, 40 min on one; with `threads: 2` and
# --jobs 4 on a 16-core workstation the 5 design runs go in parallel, then the 3 speeds:
# about 1 h in all. Known problem (docs/threshing.md, "Measured runs"): workstation.yaml
# stops with a runaway overlap at 48 ms; such a run is reported `diverged` and left out of
# the fit, so the campaign needs the scenario's stability fix to calibrate anything.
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
# Log-spaced around the plant's placeholder 1 MPa: 0.1, 0.32, 1, 3.2, 10 MPa. The rate rises
# from few unthreshed grains (weak seams) towards 100 % (seams that no tooth breaks).
design: {type: levels, from: 1.0e5, to: 1.0e7, points: 5, spacing: log}
repeats: 1
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
# A monotone rate over a log-spaced strength: a quadratic in log10(strength). If 8.25 % lies
# outside the swept rates the report says so and calibrates nothing: widen the levels.
analysis: {fit_degree: 2, fit_scale: log}
verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
