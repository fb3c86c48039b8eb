#!/usr/bin/env bash
# Runs bench_nlopt_solver (benchmarks/solvers/) and writes docs/data/solvers/nlopt.json and the
# table's block in docs/solvers.md (./run docs checks it):
#   scripts/solver_bench.sh BUILD_DIR
set -euo pipefail
build=$1
root=$(cd "$(dirname "$0")/.." && pwd)
# The revision the binaries were built from (cmake/C3toRevision.cmake writes it at build time).
revision=$(sed -n 's/.*R"c3to(\(.*\))c3to".*/\1/p' "$build/framework/bench/build_revision.cpp")
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")
mkdir -p "$root/docs/data/solvers"
"$build/bin/bench_nlopt_solver" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_context=c3to_revision="$revision",c3to_build_type="$build_type" \
  --benchmark_out="$root/docs/data/solvers/nlopt.json" --benchmark_out_format=json > /dev/null
cd "$root"
/usr/bin/python3 scripts/docs_check.py --write
