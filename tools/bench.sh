#!/usr/bin/env bash
# Builds and runs the benchmarks on one core, printing the figures the README quotes.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
build/bench/bench_sim "$@"
