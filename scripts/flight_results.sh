#!/usr/bin/env bash
# Flies S1, S2 and seeded forests with one pipeline and prints a Markdown table of the flights
# (from their own flight.json files) with the revision and CPU they ran on.
#   scripts/flight_results.sh BUILD_DIR PIPELINE.yaml OUT_DIR [SEEDS...]
set -euo pipefail
build=$1 pipeline=$2 out=$3
shift 3
seeds=${*:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
dirs=()
for scenario in s1_corridor_one_obstacle s2_corridor_obstacles; do
  for seed in $seeds; do
    dir="$out/$(basename "$pipeline" .yaml)/$scenario/$seed"
    "$build/bin/c3to" fly --no-plots --pipeline "$pipeline" --scenario "$root/examples/scenarios/$scenario.yaml" \
      --seed "$seed" --out "$dir" >/dev/null 2>&1 || true
    dirs+=("$dir")
  done
done
for seed in $seeds; do
  dir="$out/$(basename "$pipeline" .yaml)/forest/$seed"
  mkdir -p "$dir"
  sed "s/seed: 1,/seed: $seed,/" "$root/examples/scenarios/forest.yaml" > "$dir/forest.yaml"
  "$build/bin/c3to" fly --no-plots --pipeline "$pipeline" --scenario "$dir/forest.yaml" --seed "$seed" --out "$dir" \
    >/dev/null 2>&1 || true
  dirs+=("$dir")
done
echo "Revision $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ' (with local changes)'), CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
/usr/bin/python3 "$root/scripts/flight_table.py" "${dirs[@]}"
