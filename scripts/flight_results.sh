#!/usr/bin/env bash
# Runs the closed-loop flight benches, writes their digests to docs/data/flight_results/ and
# docs/flight_results.md from them.
#   scripts/flight_results.sh BUILD_DIR OUT_DIR [BENCH_NAME ...]
# BENCH_NAME: a file of examples/bench/ without .yaml (default: flights_indoor
# flights_indoor_heldout flights_corridors flights_forests flights_siren open_poles_flights, and
# real_maps real_maps_scratch atlas_doors atlas_doors_scratch mbzirc mbzirc_scratch when C3TO_DATA
# is set).
# Each bench writes OUT_DIR/NAME; a bench that fails stops the script (a table is never made from a partial run without saying so: see its "runs" row).
# To run a bench in slices on several machines, run `c3to bench --shard K/N` there and give the
# folders to scripts/flight_results.py yourself.
set -euo pipefail
build=$1 out=$2
shift 2
defaults="flights_indoor flights_indoor_heldout flights_corridors flights_forests flights_siren open_poles_flights"
# The real maps are not shipped: their benches run when C3TO_DATA names the folder that holds them.
if [[ -n "${C3TO_DATA:-}" ]]; then defaults+=" real_maps real_maps_scratch atlas_doors atlas_doors_scratch mbzirc mbzirc_scratch"; fi
names=${*:-$defaults}
root=$(cd "$(dirname "$0")/.." && pwd)
data=docs/data/flight_results
mkdir -p "$root/$data"
all="flights_indoor flights_indoor_heldout flights_corridors flights_forests flights_siren open_poles_flights real_maps real_maps_scratch atlas_doors atlas_doors_scratch mbzirc mbzirc_scratch"
for name in $names; do
  # A bench's digest is named by its place in the document (10_flights_indoor.json ...); this
  # run's replaces every earlier digest of the bench, so its tables come from one run.
  k=10
  for n in $all; do [[ $n == "$name" ]] && break; k=$((k + 1)); done
  "$build/bin/c3to" bench "$root/examples/bench/$name.yaml" --no-plots --force --out "$out/$name"
  rm -f "$root/$data"/*_"$name".json "$root/$data"/*_"$name".*.json
  /usr/bin/python3 "$root/scripts/flight_results.py" --digest "$out/$name" > "$root/$data/${k}_$name.json"
done
cd "$root"
# Slices of a bench (NN_NAME.SS.json: runs of --run or --shard, later ones superseding earlier
# ones run by run) are read in name order; a whole run of the bench above removes them.
LC_ALL=C /usr/bin/python3 scripts/flight_results.py $(LC_ALL=C ls $data/*.json) > docs/flight_results.md
echo "Wrote $root/docs/flight_results.md from $root/$data (scripts/docs_check.py checks it)"
