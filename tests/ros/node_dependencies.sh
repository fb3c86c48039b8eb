#!/usr/bin/env bash
# node_dependencies.sh <program> <library>...
# Fails when <program> needs any of the named shared libraries (given as name prefixes, e.g.
# libc3to_bench or libembree), directly (its NEEDED entries, readelf -d) or through the
# libraries it needs (ldd resolves the whole tree with the program's RUNPATH).
set -euo pipefail
program=$1
shift
[ -x "$program" ] || { echo "FAIL: $program is not an executable" >&2; exit 1; }

needed=$(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
echo "NEEDED of $(basename "$program"): $(echo $needed)"
# ldd prints 'name => path (address)'; a library it cannot find is an error of its own.
tree=$(ldd "$program")
if grep -q "not found" <<<"$tree"; then
  echo "FAIL: $(basename "$program") needs libraries that are not found:" >&2
  grep "not found" <<<"$tree" >&2
  exit 1
fi
names=$(awk '{print $1}' <<<"$tree")

status=0
for library in "$@"; do
  if hits=$(grep -E "^${library}([.-]|$)" <<<"$names"); then
    echo "FAIL: $(basename "$program") needs $(echo $hits)" >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "ok: $(basename "$program") needs none of: $*"
exit $status
