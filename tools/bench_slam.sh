#!/usr/bin/env bash
# The 2D SLAM benchmark (issues 3 and 15): graph SLAM on the Intel lab bag,
# the MIT CSAIL CARMEN log and the Freiburg hospital bag, scored with the
# Kümmerle et al. metric, one process at a time. Prints per log the SLAM's
# timing.json, the metric, and one summary row: peak memory (VmHWM), wall
# time, real-time factor (log span / wall), per-scan latency (median, p99,
# worst), accuracy, and how resident memory grows per 1000 scans and per
# 1000 m² mapped. FR-clinic is scored twice: relations at most 120 s apart
# (local) and longer ones (global consistency; "off > 1 m" counts them).
# Figures are printed, never judged: wall time is no pass criterion.
# Data comes from AIMBOT_DATA_DIR (default ../shared/data); skips when absent.
# Usage: tools/bench_slam.sh [OUT_DIR] [LOG_NAME...]   (names: intel mit-csail fr-clinic)
set -euo pipefail
cd "$(dirname "$0")/.."
data="${AIMBOT_DATA_DIR:-../shared/data}/slam2d"
aimbot="${AIMBOT_EXE:-build/tools/aimbot}"
out="${1:-runs/bench_slam}"
shift || true
if [ ! -d "$data" ]; then
  echo "bench_slam: skipped: no data at $data (set AIMBOT_DATA_DIR)"
  exit 0
fi
logs=("intel:intel.orig.bag:intel.relations" "mit-csail:mit-csail.clf:mit-csail.relations"
      "fr-clinic:fr-clinic_robotlaser.orig.bag:fr-clinic.relations")
rows=()
for entry in "${logs[@]}"; do
  IFS=: read -r name file relations <<<"$entry"
  if [ $# -gt 0 ] && [[ ! " $* " == *" $name "* ]]; then continue; fi
  if [ ! -f "$data/$file" ] || [ ! -f "$data/$relations" ]; then
    echo "bench_slam: $name skipped: $data/$file or its relations absent"
    continue
  fi
  echo "== $name"
  start=$(date +%s.%N)
  "$aimbot" slam "$data/$file" --out "$out/$name"
  end=$(date +%s.%N)
  all=$("$aimbot" slam-eval "$out/$name/trajectory.tum" "$data/$relations")
  echo "$all"
  local_eval="" global_eval=""
  if [ "$name" = fr-clinic ]; then
    local_eval=$("$aimbot" slam-eval "$out/$name/trajectory.tum" "$data/$relations" --max-span-s 120)
    global_eval=$("$aimbot" slam-eval "$out/$name/trajectory.tum" "$data/$relations" --min-span-s 120.000001)
    echo "local (<= 120 s): $local_eval"
    echo "global (> 120 s): $global_eval"
  fi
  rows+=("$(python3 - "$name" "$out/$name/timing.json" "$start" "$end" "$all" "$local_eval" "$global_eval" <<'EOF'
import json, sys
name, timing, start, end, all_eval, local_eval, global_eval = sys.argv[1:8]
t = json.load(open(timing))
wall = float(end) - float(start)
rss = t["rss_mb_at_scans"]
growth = (rss[-1][1] - rss[0][1]) / ((rss[-1][0] - rss[0][0]) / 1000) if len(rss) > 1 else float("nan")
per_area = (rss[-1][1] - rss[0][1]) / (t["mapped_area_m2"] / 1000) if len(rss) > 1 and t["mapped_area_m2"] > 0 else float("nan")
acc = json.loads(local_eval or all_eval)
glob = f'{json.loads(global_eval)["trans_over_1m"]}/{json.loads(global_eval)["matched"]} off > 1 m' if global_eval else "-"
print(f'| {name} | {t["scans"]} | {t["peak_rss_mb"]:.0f} MB | {wall:.0f} s | {t["log_span_s"] / wall:.1f}x | '
      f'{t["scan_ms_median"]:.1f} / {t["scan_ms_p99"]:.0f} / {t["scan_ms_max"]:.0f} ms | {acc["trans_mean_m"]:.4f} m, '
      f'{acc["rot_mean_deg"]:.2f} deg | {glob} | {growth:.1f} MB | {per_area:.0f} MB |')
EOF
)")
done
echo
echo "| log | scans | peak RSS | wall | real-time factor | per scan median / p99 / worst | translational, rotational error (FR-clinic: relations <= 120 s) | global (> 120 s) | RSS growth per 1000 scans | per 1000 m² mapped |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for r in "${rows[@]}"; do echo "$r"; done
