#!/usr/bin/env bash
# Set up, build, and run every test (unit, integration, scenarios, layering).
# Benchmarks are excluded (label `benchmark`; run them with tools/bench.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cd build
ctest -LE benchmark -j "${AIMBOT_JOBS:-2}" --output-on-failure --timeout 900
