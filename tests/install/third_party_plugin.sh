#!/usr/bin/env bash
# Usage: third_party_plugin.sh BUILD_DIR EXAMPLE_DIR GENERATOR SOURCE_DIR [SANITIZERS]
# Installs c3to into a scratch (non-default) prefix, builds examples/third_party_plugin and its
# field conformance test against the installed package with find_package(c3to), installs it,
# plans with its classes through the installed c3to without any --plugin-path, and runs the
# conformance test (c3to::field_conformance, over c3to::framework). Also builds a program against
# c3to::sim alone.
set -euo pipefail
build_dir=$1 example=$2 generator=$3 source_dir=$4 sanitizers=${5:-}
# A sanitizer build's libraries need the sanitizer runtime in whatever links them: the example
# and the embedding program are built with the same -fsanitize as c3to.
san_flags=() san_cxx=""
if [ -n "$sanitizers" ]; then
  san_cxx=" -fsanitize=$sanitizers"
  san_flags=(-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$sanitizers -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=$sanitizers
             -DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=$sanitizers)
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
prefix=$work/prefix
cmake --install "$build_dir" --prefix "$prefix" >/dev/null

# -std=c++14 in the flags: c3to::api must bring C++17 itself (an interface compile feature).
cmake -S "$example" -B "$work/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
      "-DCMAKE_CXX_FLAGS=-std=c++14$san_cxx" "${san_flags[@]}" >/dev/null
cmake --build "$work/build" >/dev/null || fail "the example does not build against $prefix"
plugin=$(find "$work/build" -name c3to_wall_field.so | head -n 1)
[ -n "$plugin" ] || fail "the example did not produce c3to_wall_field.so"

# The plugin exports its entry point only.
exported=$(nm -D --defined-only "$plugin" | awk '{print $3}')
[ "$exported" = c3to_plugin_descriptor ] || fail "the plugin exports more than its entry point: $exported"
# c3to_add_plugin wrote the manifest from the descriptor.
manifest=${plugin%.so}.manifest
for class in wall_field next_waypoint altitude_hold; do
  grep -q "name: $class," "$manifest" || fail "manifest $manifest does not list $class"
done

# From the build tree, through --plugin-path.
out=$(C3TO_PLUGIN_PATH= "$prefix/bin/c3to" --plugin-path "$(dirname "$plugin")" plugins --json)
for class in wall_field next_waypoint altitude_hold analytic_field quintic_polynomial; do
  grep -q "\"name\": \"$class\"" <<<"$out" || { echo "$out"; fail "class $class not listed"; }
done
grep -q "\"file\": \"$(dirname "$plugin")" <<<"$out" || fail "wall_field not loaded from the example build"

# Installed: it must land in the plugin directory of the c3to at $prefix, whatever the example's
# own install prefix, and that c3to must find it with no --plugin-path.
cmake --install "$work/build" >/dev/null
[ -f "$prefix/lib/c3to/plugins/c3to_wall_field.so" ] || fail "the plugin was not installed into $prefix/lib/c3to/plugins"
[ -f "$prefix/lib/c3to/plugins/c3to_wall_field.manifest" ] || fail "the manifest was not installed with the plugin"
out=$(C3TO_PLUGIN_PATH= "$prefix/bin/c3to" plugins --json)
grep -q "\"file\": \"$prefix/lib/c3to/plugins/c3to_wall_field.so\"" <<<"$out" || { echo "$out"; fail "installed plugin not found"; }

# Plan with the third-party goal selector and cost term.
cat >"$work/pipeline.yaml" <<'YAML'
field: {plugin: analytic_field, params: {world_file: "${scenario}"}}
trajectory: {plugin: quintic_polynomial}
goal_selector: {plugin: next_waypoint, params: {lookahead: 6}}   # waypoint 6, past the pole
stages:
  - name: initial
    solver: {plugin: ceres}
    costs:
      - {term: waypoint_fit, weight: 10}
      - {term: coefficient_smoothness, weight: 1}
  - name: main
    solver: {plugin: ceres}
    costs:
      - {term: path_length, weight: 1, samples: 5}
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.5, samples: 5}
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: altitude_hold, weight: 1, height: 0.0, samples: 8}
      - {term: goal, weight: 10000}
YAML
C3TO_PLUGIN_PATH= "$prefix/bin/c3to" plan --pipeline "$work/pipeline.yaml" \
  --scenario "$source_dir/examples/scenarios/s1_corridor_one_obstacle.yaml" --out "$work/plan" >"$work/plan.txt" \
  || { cat "$work/plan.txt"; fail "planning with the example's classes failed"; }
grep -q '"goal_status": "ok"' "$work/plan/result.json" || fail "next_waypoint did not choose the goal"

# A program embedding c3to links c3to::sim for the installed io.hpp and sensor_sim.hpp.
cmake -S "$source_dir/tests/install/embedding" -B "$work/embedding" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release ${san_cxx:+"-DCMAKE_CXX_FLAGS=$san_cxx"} "${san_flags[@]}" >/dev/null
cmake --build "$work/embedding" >/dev/null || fail "a program using c3to::sim does not build"
"$work/embedding/scan_to_ply" "$work/scan.ply" || fail "the embedding program failed"

# The installed conformance checks, built into the example's own test (c3to_add_field_conformance_test).
tests=$(ctest --test-dir "$work/build" -N | grep -c "WallFieldConformance\." || true)
[ "$tests" -ge 4 ] || fail "the example registered $tests conformance tests, expected 4"
ctest --test-dir "$work/build" --output-on-failure >"$work/ctest.log" 2>&1 ||
  { cat "$work/ctest.log"; fail "wall_field does not pass the field conformance tests"; }

echo "third-party plugin built against $prefix, installed there, planned with and passes the $tests field conformance tests"
