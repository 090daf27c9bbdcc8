#!/usr/bin/env bash
# Set up, build, and run every test (unit, integration, scenarios, layering).
# Benchmarks are excluded (label `benchmark`; run them with tools/bench.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# Headless Chromium checks the report page (test_report_browser), and must
# be there: without it that test fails rather than skips.
AIMBOT_EXTRA_PACKAGES="chromium" tools/setup.sh
export AIMBOT_REQUIRE_BROWSER=1
cd build
ctest -LE benchmark -j "${AIMBOT_JOBS:-2}" --output-on-failure --timeout 900
