#!/usr/bin/env bash
# Runs one of the project's Google Benchmark programs with 5 repetitions into docs/data/NAME.json,
# recording the build's revision and type and the conditions in its context, then regenerates the
# docs' blocks (scripts/gbench_table.py reads the file; ./run docs checks them):
#   scripts/gbench_run.sh BUILD_DIR PROGRAM NAME [CONDITIONS] [benchmark flags ...]
# e.g. scripts/gbench_run.sh build planner_benchmark planner/planner "the machine's other work paused"
set -euo pipefail
build=$1 program=$2 name=$3
conditions=${4:-}
shift $(( $# < 4 ? $# : 4 ))
root=$(cd "$(dirname "$0")/.." && pwd)
revision=$(sed -n 's/.*R"c3to(\(.*\))c3to".*/\1/p' "$build/framework/bench/build_revision.cpp")
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")
mkdir -p "$(dirname "$root/docs/data/$name.json")"
"$build/bin/$program" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_context=c3to_revision="$revision",c3to_build_type="$build_type",c3to_conditions="${conditions//,/;}" \
  --benchmark_out="$root/docs/data/$name.json" --benchmark_out_format=json "$@" > /dev/null
cd "$root"
# The machine's own names (its host name, the build folder) say nothing of the run.
/usr/bin/python3 -c '
import json, sys
path, build = sys.argv[1], sys.argv[2]
data = json.load(open(path))
data["context"].pop("host_name", None)
data["context"]["executable"] = data["context"]["executable"].replace(build.rstrip("/") + "/", "BUILD/")
json.dump(data, open(path, "w"), indent=2)
' "docs/data/$name.json" "$(cd "$build" && pwd)"
/usr/bin/python3 scripts/docs_check.py --write
