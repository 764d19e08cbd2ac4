# The study chain in seconds (CI; tests/calib StudyRunner.*): the CI bounce campaign (a soft
# sphere) calibrates the glume-steel restitution, which is fed into the CI inclined-plate
# campaign's glume-steel interaction; that one calibrates the static friction. The numbers
# mean nothing: a test of the chain, not of the study (scenarios/study/study.yaml).
name: study-ci
scales:
  reduced: the CI campaigns of scenarios/calibration/ci (stand-in specimens)
steps:
  - name: bounce
    campaign: ../../calibration/ci/bounce-restitution-ci.yaml
    note: Table 2's chain with a sphere.
    feed:
      - {factor: x1_restitution, parameter: restitution, pairs: [[glume, steel]]}
  - name: incline-sliding
    campaign: ../../calibration/ci/incline-static-friction-ci.yaml
    note: Table 3's chain with a flat block.
    feed:
      - {factor: x2_static_friction, parameter: static_friction, pairs: [[glume, steel]]}
