# The glume-glume bond-strength campaign of calibrate-glume-bond.yaml on a bench small enough
# for 2 cores: 3 coarse plants (84 grains, rigid grains and rigid half glumes) of
# workstation.yaml for 0.05 s instead of 20 for 0.08 s. Calibrates the seam strength (bond
# type half_glume_half_glume, critical normal and shear stress set together) for which the
# non-threshing rate at 600 r/min is the bench's 8.25 % (seed paper §4), then runs that
# strength at 500, 600 and 700 r/min and reports the relative error at 600 r/min beside the
# study's 4.36 % (docs/calibration.md §8.10: the measured result).
#
#   flail calibrate scenarios/threshing/calibrate-glume-bond-reduced.yaml --out runs/cal/glume-bond-reduced --jobs 2
#
# 8 strengths x 2 seeds + 3 speeds x 3 repeats = 25 runs of 10 971 spheres and 66 488 steps
# of 7.5e-7 s (40 % of the Rayleigh step; docs/calibration.md §8.10 has the measured time).
# The calibrated strength belongs to this bench and this glume model: the rate is read at
# 0.05 s, after the plants' first pass along the concave, with 84 grains (one grain is
# 1.2 %). Bonded half glumes (calibrate-glume-bond-reduced-bonded.yaml) load their seams
# differently and calibrate another strength.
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
# Around the step (docs/calibration.md §8.10: 2.4 % at 45 kPa, 49 % at 100 kPa, 92 % at
# 150 kPa), denser where the rate climbs through the target. Two seeds per level: one seed
# per level placed the curve a few points off (the 3 verification repeats at the strength
# it gave read 13 % for a target of 8.25 %, §8.10).
design: {type: levels, levels: [3.0e4, 4.5e4, 5.5e4, 6.5e4, 8.0e4, 1.0e5, 1.5e5, 2.2e5]}
repeats: 2
seed: 1
response: non_threshing_rate_pct
target: {value: 8.25, quantity: bench non-threshing rate at 12 kg/s and 600 r/min (%)}
# The rate is the fraction of grains whose peak seam stress stayed below the strength: a
# logistic curve from 0 to 100 % over log10 of the strength (a quadratic cannot follow its
# foot and its plateau at once).
analysis: {fit_model: logistic, fit_scale: log}
verification: {repeats: 3, drum_speed_rpm: [500, 600, 700]}
study: {source: seed paper §4, verification: 7.89, verification_error_pct: 4.36}
