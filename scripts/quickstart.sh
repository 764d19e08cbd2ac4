#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job: the workstation threshing
# scenario (scenarios/threshing/workstation.yaml: 20 coarse wheat plants fed into the study's
# tangential threshing drum at 600 r/min) into runs/, and prints where its report is.
# Arguments are passed to `flail run` instead (e.g. `bash scripts/quickstart.sh my.yaml`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target flail
if [ "$#" -gt 0 ]; then
  exec ./build/release/flail run "$@"
fi
out="runs/threshing-workstation-$(date +%Y%m%d-%H%M%S)"
./build/release/flail run scenarios/threshing/workstation.yaml --out "$out"
echo "run folder: $out"
echo "report:     $out/report.md (figures beside it; open $out/particles.pvd in ParaView)"
