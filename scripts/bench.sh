#!/usr/bin/env bash
# The project's benchmarks, by group (called by `./run bench`, which builds first).
#   scripts/bench.sh BUILD_DIR [GROUP] [benchmark flags...]
# Groups: planner, planner_fields (the loop on voxel ESDF and SIREN), solvers, fields, voxel,
# siren, all (default: planner). Google Benchmark
# programs get --benchmark_repetitions=5 --benchmark_report_aggregates_only=true unless flags
# are given; quote medians from one run (this machine is noisy). Results: docs/*.md.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=$1
shift
group=${1:-planner}
[ $# -gt 0 ] && shift
flags=("$@")
[ ${#flags[@]} -gt 0 ] || flags=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true)

google_benchmark() { echo "== $1"; "$BUILD_DIR/bin/$1" "${flags[@]}"; }

run_group() {
  case "$1" in
    planner) google_benchmark planner_benchmark ;;
    planner_fields) google_benchmark planner_fields_benchmark ;;
    solvers) google_benchmark bench_nlopt_solver ;;
    fields) google_benchmark field_benchmarks ;;
    voxel) google_benchmark voxel_query_bench && scripts/bench_voxel.sh "$BUILD_DIR" ;;
    siren) google_benchmark siren_query_benchmark && "$BUILD_DIR/bin/siren_accuracy_benchmark" ;;
    *) echo "unknown benchmark group '$1' (planner, planner_fields, solvers, fields, voxel, siren, all)" >&2; exit 2 ;;
  esac
}

if [ "$group" = all ]; then
  for g in planner planner_fields solvers fields voxel siren; do run_group "$g"; done
else
  run_group "$group"
fi
