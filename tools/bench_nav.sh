#!/usr/bin/env bash
# Navigation benchmark (issue 11): every nav_* scenario with many goals and
# several seeds, and the same task on worlds from the generator; prints one
# line of the issue's metrics per run and the totals. Long (tens of minutes):
# not in tools/test.sh.
#   tools/bench_nav.sh [OUT_DIR] [GOALS] [SEEDS] [GENERATED_SEEDS]
# defaults: build/bench_nav, 200 goals, seeds "1", generated worlds "1 2 3 4 5".
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${AIMBOT_EXE:-build/tools/aimbot}"
out="${1:-build/bench_nav}"
goals="${2:-200}"
seeds="${3:-1}"
generated="${4:-1 2 3 4 5}"
mkdir -p "$out"
root="$(pwd)"

# One run: the scenario file, its name for the table.
run() {
  local yaml="$1" name="$2" seed="$3"
  local dir="$out/$name.seed$seed"
  local status=0
  "$exe" run "$yaml" --out "$dir" --seed "$seed" > "$dir.log" 2>&1 || status=$?
  python3 - "$dir/metrics.json" "$name" "$seed" "$status" <<'PY'
import json, sys
path, name, seed, status = sys.argv[1:]
try:
    m = json.load(open(path))["metrics"]
except Exception as e:
    print(f"| {name} | {seed} | no metrics ({e}) |"); sys.exit(0)
g = lambda k: m.get(k) if m.get(k) is not None else float("nan")
fails = ", ".join(f"{k[12:]} {int(v)}" for k, v in m.items() if k.startswith("nav_failure_"))
print(f"| {name} | {seed} | {int(g('goals_reached'))}/{int(g('goals'))} | {int(g('collisions'))} | {int(g('table_top_contacts'))} "
      f"| {g('path_length_ratio'):.3f} (max {g('path_length_ratio_max'):.2f}) | {g('recoveries_per_km'):.1f} "
      f"| {100*g('goal_pose_error_m'):.1f} / {100*g('goal_pose_error_max_m'):.1f} cm | {g('nav_driven_m'):.0f} m "
      f"| {g('real_time_factor'):.1f}x | exit {status} {fails} |")
PY
}

echo "| run | seed | reached | collisions | table tops | path ratio | recoveries/km | pose error mean / max | driven | speed | notes |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for scenario in scenarios/nav_*.yaml; do
  name="$(basename "$scenario" .yaml)"
  yaml="$out/$name.yaml"
  # Same scenario, more goals, absolute paths, time for them.
  sed -e "s|count: [0-9]*|count: $goals|" -e "s|\.\./worlds/|$root/worlds/|" \
      -e "s|^duration_s: .*|duration_s: $((goals * 60))|" "$scenario" > "$yaml"
  for seed in $seeds; do run "$yaml" "$name" "$seed"; done
done
for g in $generated; do
  world="$out/generated_$g.sdf"
  "$exe" world generate --seed "$g" --out "$world" > /dev/null
  start="$(sed -n 's/.*Suggested start pose: x = \([0-9.]*\), y = \([0-9.]*\).*/{x_m: \1, y_m: \2, yaw_deg: 0}/p' "$world")"
  yaml="$out/generated_$g.yaml"
  cat > "$yaml" <<YAML
name: nav_generated_$g
world: $world
duration_s: $((goals * 60))
start: $start
sensors:
  camera: {rate_hz: 2}
stack:
  localization: {mode: amcl}
goals: {count: $goals, min_leg_m: 2.0}
YAML
  for seed in $seeds; do run "$yaml" "nav_generated_$g" "$seed"; done
done
