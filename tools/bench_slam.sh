#!/usr/bin/env bash
# The 2D SLAM benchmark (issue 3): graph SLAM on the Intel lab bag and the
# MIT CSAIL CARMEN log, scored with the Kümmerle et al. metric over all
# relations, one core. Prints per log the SLAM timing line and the metric.
# Data comes from AIMBOT_DATA_DIR (default ../shared/data); skips when absent.
set -euo pipefail
cd "$(dirname "$0")/.."
data="${AIMBOT_DATA_DIR:-../shared/data}/slam2d"
aimbot="${AIMBOT_EXE:-build/tools/aimbot}"
out="${1:-runs/bench_slam}"
if [ ! -d "$data" ]; then
  echo "bench_slam: skipped: no data at $data (set AIMBOT_DATA_DIR)"
  exit 0
fi
for log in intel.orig.bag:intel.relations mit-csail.clf:mit-csail.relations; do
  name="${log%%.*}"
  file="${log%%:*}"
  relations="${log##*:}"
  echo "== $name"
  "$aimbot" slam "$data/$file" --out "$out/$name"
  "$aimbot" slam-eval "$out/$name/trajectory.tum" "$data/$relations"
done
