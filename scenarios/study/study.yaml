# The seed paper's whole calibration and verification chain (docs/study.md), one campaign per
# table, each calibrated value fed into the campaigns after it:
#   bounce (Table 2)            -> glume-steel restitution
#   incline-sliding (Table 3)   -> glume-steel static friction
#   incline-rolling (Table 4)   -> glume-steel rolling friction (when it calibrates)
#   accumulation-steepest-ascent (Table 5): the region of the glume-glume parameters
#   accumulation-ccd (Tables 6-7, 3.2.3) -> glume-glume restitution, static, rolling friction
#   threshing-glume-bond (§4): the seam strength for the bench's 8.25 % non-threshing rate,
#                               verified at 500, 600 and 700 r/min (glume-steel fed; glume-glume
#                               the study's, see the campaign file)
#
#   flail study scenarios/study/study.yaml --out runs/study-chain --jobs 2              # reduced
#   flail study scenarios/study/study.yaml --out runs/study-full --scale full --jobs 32  # the study's sizes
#
# Committed results of the reduced chain: docs/results/study/ (its README names the commit).
name: study
scales:
  reduced: >-
    the study's designs and levels; the bounce, incline and threshing rigs as in the files; the
    accumulation piles of 200 coarse half glumes in a cylinder of radius 10 mm (the study gives
    no count), one run per steepest-ascent group and per CCD point and two verification
    repeats (the study: five repeats each); threshing on 3
    plants with one seed per strength and per speed (the bench: a continuous 12 kg/s feed).
  full: >-
    five repeats of every accumulation point on piles of 1000 coarse half glumes in a
    cylinder of radius 20 mm, and threshing on the 20 plants of
    scenarios/study/threshing-workstation.yaml with three seeds per strength.
steps:
  - name: bounce
    campaign: bounce.yaml
    note: Table 2, the glume's bounce on a steel plate from 100 mm (rebound of the centre of mass, flat release).
    feed:
      - {factor: x1_restitution, parameter: restitution, pairs: [[glume, steel]]}
  - name: incline-sliding
    campaign: incline-sliding.yaml
    note: Table 3, the glume's sliding angle on a tilting steel plate.
    feed:
      - {factor: x2_static_friction, parameter: static_friction, pairs: [[glume, steel]]}
  - name: incline-rolling
    campaign: incline-rolling.yaml
    note: Table 4, the grain-filled glume's rolling angle (docs/study.md §3.3 on why it reads the shell's tessellation).
    feed:
      - {factor: x3_rolling_friction, parameter: rolling_friction, pairs: [[glume, steel]]}
  - name: accumulation-steepest-ascent
    campaign: accumulation-steepest-ascent.yaml
    full: full/accumulation-steepest-ascent.yaml
    note: Table 5, the steepest ascent of the half glumes' angle of repose.
  - name: accumulation-ccd
    campaign: accumulation-ccd.yaml
    full: full/accumulation-ccd.yaml
    note: Tables 6-7 and §3.2.3, the central composite design, quadratic model, ANOVA, optimum and verification.
    feed:
      - {factor: X1_restitution, parameter: restitution, pairs: [[glume, glume]]}
      - {factor: X2_static_friction, parameter: static_friction, pairs: [[glume, glume]]}
      - {factor: X3_rolling_friction, parameter: rolling_friction, pairs: [[glume, glume]]}
  - name: threshing-glume-bond
    campaign: threshing-glume-bond.yaml
    full: full/threshing-glume-bond.yaml
    note: §4, the non-threshing rate after the crop has passed the drum, at 500, 600 and 700 r/min.
