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
#   bash scripts/collect-study-results.sh CAMPAIGN_OUT DEST   # one campaign folder (flail calibrate --out)
#     e.g. runs/pile-size/pile-100 docs/results/study/pile-size/pile-100
set -Eeuo pipefail
cd "$(dirname "$0")/.."
src=${1:-runs/study-chain}
dest=${2:-docs/results/study}
collect_step() {  # campaign folder, destination
  local step=$1 out=$2
  mkdir -p "$out"
  for f in campaign.yaml scenario.yaml results.csv report.md report.json; do [[ -f $step/$f ]] && cp "$step/$f" "$out/"; done
  [[ -d $step/figures ]] && { rm -rf "$out/figures"; cp -r "$step/figures" "$out/"; }
  local first
  first=$(ls -d "$step"/runs/*/ 2>/dev/null | head -1 || true)
  # (not for a rig whose scenario lists every sphere of a pile: megabytes that the campaign
  # text and the run's seed reproduce exactly)
  if [[ -n $first && -f $first/scenario.resolved.yaml && $(stat -c %s "$first/scenario.resolved.yaml") -lt 524288 ]]; then
    cp "$first/scenario.resolved.yaml" "$out/first-run.scenario.yaml"
  fi
  if [[ -d $step/runs ]]; then
    for run in "$step"/runs/*/; do
      local r
      r=$(basename "$run")
      mkdir -p "$out/runs/$r"
      for f in result.json pile.png; do [[ -f $run/$f ]] && cp "$run/$f" "$out/runs/$r/"; done
      # A threshing run's own report: summary, report.md and its figures (non-threshing rate
      # over time, grains per receiving bin, drum torque and power, velocity traces).
      if [[ -f $run/report.md && -f $run/summary.json ]]; then
        cp "$run/report.md" "$run/summary.json" "$out/runs/$r/"
        for png in "$run"/*.png; do [[ -f $png ]] && cp "$png" "$out/runs/$r/"; done
      fi
    done
  fi
  return 0
}
if [[ ! -f $src/report.json || -f $src/campaign.yaml ]]; then
  [[ -f $src/campaign.yaml && -f $src/results.csv ]] || { echo "collect-study-results: $src holds neither a study (report.json) nor a campaign (campaign.yaml, results.csv)" >&2; exit 2; }
  [[ $# -ge 2 ]] || { echo "collect-study-results: a campaign folder needs DEST" >&2; exit 2; }
  collect_step "$src" "$dest"
  echo "collect-study-results: $src -> $dest ($(du -sh "$dest" | cut -f1))"
  exit 0
fi
mkdir -p "$dest"
cp "$src/report.md" "$src/report.json" "$dest/"
for step in "$src"/*/; do
  [[ -f $step/campaign.yaml ]] || continue
  collect_step "$step" "$dest/$(basename "$step")"
done
echo "collect-study-results: $src -> $dest ($(du -sh "$dest" | cut -f1))"
