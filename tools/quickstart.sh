#!/usr/bin/env bash
# Set up, build, and run the default simulated mission (explore seed_lab,
# plan and take the scans, reconstruct); prints where its report is.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the command the demo runs; the tests build in tools/test.sh.
AIMBOT_BUILD_TARGETS=aimbot tools/setup.sh
out="${1:-runs/quickstart}"
status=0
build/tools/aimbot run scenarios/mission_seed_lab.yaml --out "$out" || status=$?
echo "quickstart: open $(pwd)/$out/report.html"
exit $status
