#!/usr/bin/env bash
# The generated docs match their inputs (scripts/docs_check.py), and the check fails on a figure
# edited by hand, naming the file, and --write restores it.
#   tests/docs/docs_check_test.sh SOURCE_DIR
set -euo pipefail
src=$1
/usr/bin/python3 "$src/scripts/docs_check.py" --root "$src"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$src/docs" "$src/scripts" "$src/README.md" "$tmp/"
doc="$tmp/docs/flight_results.md"
grep -q "(100%)" "$doc" || { echo "docs/flight_results.md has no '(100%)' figure to edit"; exit 1; }
sed -i '0,/(100%)/s//(99%)/' "$doc"
if out=$(/usr/bin/python3 "$tmp/scripts/docs_check.py" --root "$tmp" 2>&1); then
  echo "the check passed a hand-edited figure:"; echo "$out"; exit 1
fi
grep -q "docs/flight_results.md: differs from the output of" <<<"$out" || { echo "unexpected message: $out"; exit 1; }
/usr/bin/python3 "$tmp/scripts/docs_check.py" --root "$tmp" --write >/dev/null
/usr/bin/python3 "$tmp/scripts/docs_check.py" --root "$tmp"
! grep -q "(99%)" "$doc" || { echo "--write left the edited figure"; exit 1; }
echo "docs check: passes on the repository, fails on an edited figure, --write restores it"
