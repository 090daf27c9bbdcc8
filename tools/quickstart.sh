#!/usr/bin/env bash
# Set up, build, and run the default simulated mission; prints its report.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out="${1:-runs/quickstart}"
status=0
build/tools/aimbot run scenarios/seed_lab_tour.yaml --out "$out" || status=$?
echo "quickstart: open $(pwd)/$out/report.html"
exit $status
