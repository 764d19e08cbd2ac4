#!/usr/bin/env bash
# Copies what a study run measured into docs/results/study/ (docs/study.md): the study's
# report.md and report.json, and per step the campaign text that ran (with its fed values),
# results.csv, report.md, report.json, figures/, each run's result.json (and pile.png; a
# threshing run's summary.json, report.md and PNG figures), and
# the resolved scenario of the step's first run (first-run.scenario.yaml: the exact rig
# scenario; the others differ only in the factor values and seed of results.csv). No VTK, no
# traces.
#
#   bash scripts/collect-study-results.sh [STUDY_OUT=runs/study-chain] [DEST=docs/results/study]
set -Eeuo pipefail
cd "$(dirname "$0")/.."
src=${1:-runs/study-chain}
dest=${2:-docs/results/study}
[[ -f $src/report.json ]] || { echo "collect-study-results: $src/report.json is missing (run flail study first)" >&2; exit 2; }
mkdir -p "$dest"
cp "$src/report.md" "$src/report.json" "$dest/"
for step in "$src"/*/; do
  name=$(basename "$step")
  [[ -f $step/campaign.yaml ]] || continue
  mkdir -p "$dest/$name"
  for f in campaign.yaml scenario.yaml results.csv report.md report.json; do [[ -f $step/$f ]] && cp "$step/$f" "$dest/$name/"; done
  [[ -d $step/figures ]] && { rm -rf "$dest/$name/figures"; cp -r "$step/figures" "$dest/$name/"; }
  first=$(ls -d "$step"/runs/*/ 2>/dev/null | head -1 || true)
  # (not for a rig whose scenario lists every sphere of a pile: megabytes that the campaign
  # text and the run's seed reproduce exactly)
  if [[ -n $first && -f $first/scenario.resolved.yaml && $(stat -c %s "$first/scenario.resolved.yaml") -lt 524288 ]]; then
    cp "$first/scenario.resolved.yaml" "$dest/$name/first-run.scenario.yaml"
  fi
  if [[ -d $step/runs ]]; then
    for run in "$step"/runs/*/; do
      r=$(basename "$run")
      mkdir -p "$dest/$name/runs/$r"
      for f in result.json pile.png; do [[ -f $run/$f ]] && cp "$run/$f" "$dest/$name/runs/$r/"; done
      # A threshing run's own report: summary, report.md and its figures (non-threshing rate
      # over time, grains per receiving bin, drum torque and power, velocity traces).
      if [[ -f $run/report.md && -f $run/summary.json ]]; then
        cp "$run/report.md" "$run/summary.json" "$dest/$name/runs/$r/"
        for png in "$run"/*.png; do [[ -f $png ]] && cp "$png" "$dest/$name/runs/$r/"; done
      fi
    done
  fi
done
echo "collect-study-results: $src -> $dest ($(du -sh "$dest" | cut -f1))"
