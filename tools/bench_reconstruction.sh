#!/usr/bin/env bash
# The colour-ICP paper's three drives with every registration method side by
# side (frame to frame, then with the paper's remedy of re-registering every
# 5th frame against the frame 5 back), and the default pipeline's refinement.
# Prints drift (% of the camera's path) and seconds per scan. Minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${AIMBOT_EXE:-build/tools/aimbot}"
OUT="${1:-build/bench_reconstruction_runs}"
for s in bench/scenarios/seed_lab_*_methods.yaml; do
  name=$(basename "$s" .yaml)
  "$EXE" run "$s" --out "$OUT/$name" > "$OUT.$name.log" 2>&1 || true
  echo "== $name"
  grep -E "recon_(estimate|sequential|refined|fast|color_icp|gicp)[a-z_]*_(drift_pct|per_scan_wall_s|fallbacks)|recon_per_scan_wall_s" "$OUT.$name.log" || cat "$OUT.$name.log"
done
