#!/usr/bin/env bash
# Usage: runtime_files.sh BUILD_DIR SOURCE_DIR
# An installed c3to needs no source checkout: installs into a scratch prefix, checks that the
# binary holds no source or build path, then, from a folder outside both trees, flies the
# embedded scenario with the installed c3to and checks its plots, and draws a probe heat map.
# Last, with the installed plot script removed (the checkout still has its own), fly must refuse,
# naming the file and where it looked: the installed c3to reads the prefix's copy and no other.
set -euo pipefail
build_dir=$(cd "$1" && pwd) source_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
is_png() { [ "$(head -c 8 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
prefix=$work/prefix
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
c3to=$prefix/bin/c3to
for script in plot_flight.py plot_slice.py; do
  [ -f "$prefix/share/c3to/scripts/$script" ] || fail "$script was not installed into $prefix/share/c3to/scripts"
done

# The source and build folders compiled in as strings of their own (a path joined at run time
# with a file's name), or any path to a file inside the checkout's scripts/ or the build's share/.
# (Source file names in assertion and sanitizer messages are not runtime files and may stay.)
# Only the strings a running c3to can read: a sanitizer build's debug sections name the build
# folder as their compilation directory.
objcopy -O binary --only-section=.rodata --only-section=.data.rel.ro --only-section=.data "$c3to" "$work/loaded_strings"
hits=$(strings "$work/loaded_strings" | grep -xF -e "$source_dir" -e "$source_dir/" -e "$build_dir" -e "$build_dir/" || true)
hits+=$(strings "$work/loaded_strings" | grep -F -e "$source_dir/scripts" -e "$build_dir/share" || true)
[ -z "$hits" ] || fail "$c3to still names the source or build tree: $hits"

# Run from an unrelated folder, with only the installed plugins.
mkdir "$work/elsewhere"
cd "$work/elsewhere"
export C3TO_PLUGIN_PATH=
"$c3to" fly --out "$work/fly" >"$work/fly.txt" 2>&1 || { cat "$work/fly.txt"; fail "the installed c3to fly failed"; }
grep -q "^Plots: " "$work/fly.txt" || { cat "$work/fly.txt"; fail "the installed c3to fly drew no plots"; }
for plot in top_view side_view view_3d clearance loop_time; do
  png=$work/fly/$plot.png
  is_png "$png" || fail "$png is not a PNG file"
done

printf 'world: [{type: sphere, centre: [0, 0, 1.5], radius: 1}]\n' >"$work/world.yaml"
"$c3to" probe --field analytic_field --param "world_file=$work/world.yaml" --slice z=1.5 -o "$work/slice.csv" \
  >"$work/probe.txt" 2>&1 || { cat "$work/probe.txt"; fail "the installed c3to probe failed"; }
is_png "$work/slice.png" ||
  { cat "$work/probe.txt"; fail "the installed c3to probe drew no heat map $work/slice.png"; }

rm "$prefix/share/c3to/scripts/plot_flight.py"
status=0
"$c3to" fly --out "$work/fly-again" >"$work/missing.txt" 2>&1 || status=$?
[ "$status" -eq 2 ] || { cat "$work/missing.txt"; fail "fly without its installed plot script exited $status, expected 2"; }
grep -qF "scripts/plot_flight.py: c3to's runtime file is missing: looked for $prefix/share/c3to/scripts/plot_flight.py" \
  "$work/missing.txt" || { cat "$work/missing.txt"; fail "the error does not name the file and where it looked"; }
[ ! -e "$work/fly-again" ] || fail "fly without its plot script left $work/fly-again behind"

echo "installed c3to flew and drew its plots from $prefix/share/c3to, with no source or build path compiled in"
