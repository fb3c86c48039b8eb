#!/usr/bin/env bash
# Runs the closed-loop flight benches and writes docs/flight_results.md from their outputs.
#   scripts/flight_results.sh BUILD_DIR OUT_DIR [BENCH_NAME ...]
# BENCH_NAME: a file of examples/bench/ without .yaml (default: flights_indoor
# flights_indoor_heldout flights_corridors flights_forests flights_siren open_poles_flights, and
# real_maps real_maps_scratch when C3TO_DATA is set).
# Each bench writes OUT_DIR/NAME; a bench that fails stops the script (a table is never made from a partial run without saying so: see its "runs" row).
# To run a bench in slices on several machines, run `c3to bench --shard K/N` there and give the
# folders to scripts/flight_results.py yourself.
set -euo pipefail
build=$1 out=$2
shift 2
defaults="flights_indoor flights_indoor_heldout flights_corridors flights_forests flights_siren open_poles_flights"
# The real maps are not shipped: their benches run when C3TO_DATA names the folder that holds them.
if [[ -n "${C3TO_DATA:-}" ]]; then defaults+=" real_maps real_maps_scratch"; fi
names=${*:-$defaults}
root=$(cd "$(dirname "$0")/.." && pwd)
dirs=()
for name in $names; do
  "$build/bin/c3to" bench "$root/examples/bench/$name.yaml" --no-plots --out "$out/$name"
  dirs+=("$out/$name")
done
/usr/bin/python3 "$root/scripts/flight_results.py" "${dirs[@]}" > "$root/docs/flight_results.md"
echo "Wrote $root/docs/flight_results.md"
