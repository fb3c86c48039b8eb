#!/usr/bin/env bash
# Usage: third_party_plugin.sh BUILD_DIR EXAMPLE_DIR GENERATOR
# Installs c3to, builds the example plugin and its conformance test against the installed
# package, loads the plugin with the installed c3to and runs the conformance test.
set -euo pipefail
build_dir=$1 example=$2 generator=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
cmake -S "$example" -B "$work/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
plugin=$(find "$work/build" -name c3to_wall_field.so | head -n 1)
[ -n "$plugin" ] || { echo "FAIL: the example did not produce c3to_wall_field.so"; exit 1; }
# The installed c3to finds its own plugins relative to itself, and the example through --plugin-path.
out=$(C3TO_PLUGIN_PATH= "$prefix/bin/c3to" --plugin-path "$(dirname "$plugin")" plugins --json)
for class in wall_field analytic_field quintic_polynomial; do
  grep -q "\"name\": \"$class\"" <<<"$out" || { echo "FAIL: class $class not listed"; echo "$out"; exit 1; }
done
grep -q "\"file\": \"$(dirname "$plugin")" <<<"$out" || { echo "FAIL: wall_field not loaded from the example build"; exit 1; }
# The installed conformance checks, built into the example's own test (c3to_add_field_conformance_test).
tests=$(ctest --test-dir "$work/build" -N | grep -c "WallFieldConformance\." || true)
[ "$tests" -ge 4 ] || { echo "FAIL: the example registered $tests conformance tests, expected 4"; exit 1; }
ctest --test-dir "$work/build" --output-on-failure >"$work/ctest.log" 2>&1 ||
  { echo "FAIL: wall_field does not pass the field conformance tests"; cat "$work/ctest.log"; exit 1; }
echo "third-party plugin built against $prefix, loaded, and passes the $tests field conformance tests"
