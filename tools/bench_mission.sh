#!/usr/bin/env bash
# Mission benchmark (issue 12): `aimbot sweep` of every mission scenario over
# seeds, and of the seed_lab mission over worlds from the generator; each
# sweep prints mean, worst and every failure with its seed, and writes
# sweep.csv / sweep.txt into its folder. Long (an hour and more on 2 cores):
# not in tools/test.sh.
#   tools/bench_mission.sh [OUT_DIR] [SEEDS] [WORLDS] [JOBS]
# defaults: build/bench_mission, seeds 1-5, generated worlds 1-10, 2 runs at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${AIMBOT_EXE:-build/tools/aimbot}"
out="${1:-build/bench_mission}"
seeds="${2:-1-5}"
worlds="${3:-1-10}"
jobs="${4:-2}"
mkdir -p "$out"
status=0
for scenario in scenarios/mission_*.yaml scenarios/bench/mission_*.yaml; do
  name="$(basename "$scenario" .yaml)"
  echo "== $name, seeds $seeds"
  "$exe" sweep "$scenario" --seeds "$seeds" --jobs "$jobs" --out "$out/$name" || status=1
done
# Any building, not only the shipped ones: the generator's worlds, each at
# its suggested start.
echo "== generated_mission over generated worlds $worlds"
"$exe" sweep scenarios/bench/generated_mission.yaml --worlds "$worlds" --jobs "$jobs" --out "$out/generated" || status=1
exit $status
