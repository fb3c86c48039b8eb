#!/usr/bin/env bash
# Fuzzes the point-cloud and path readers with libFuzzer (clang, ASan + UBSan).
#
#   scripts/fuzz.sh [--seconds N] [--out DIR] [target ...]
#
# Targets: pcd ply xyz bz2 csv yaml (default: all). Each runs N seconds (default 60) from a seed
# corpus of valid files; crashes are written to DIR/<target>/ and make the script exit 1.
# The test suite runs it for a few seconds per target (tests/fuzz/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
out=build/fuzz
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(pcd ply xyz bz2 csv yaml)
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (scripts/install-deps.sh installs clang)" >&2; exit 2; }
mkdir -p "$out"

sources=(framework/io/pcd.cpp framework/io/ply.cpp framework/io/xyz.cpp framework/io/path.cpp framework/io/file_bytes.cpp
         framework/api/yaml_read.cpp framework/api/params.cpp tests/fuzz/fuzz_readers.cpp)
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Iinclude -Iframework -I/usr/include/eigen3)

seed() {  # a few valid inputs per target
  local dir=$1 target=$2
  mkdir -p "$dir"
  case "$target" in
    pcd) printf 'VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 4\n5 6 7 8\n' > "$dir/ascii"
         printf 'FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA binary\n\0\0\x80?\0\0\0@\0\0@@' > "$dir/binary"
         printf 'FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA binary_compressed\n\x0d\0\0\0\x0c\0\0\0\x0b\0\0\x80?\0\0\0@\0\0@@' > "$dir/compressed" ;;
    ply) printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n4 5 6\n' > "$dir/ascii"
         printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n\0\0\x80?\0\0\0@\0\0@@' > "$dir/binary" ;;
    xyz) printf '# scan\n1 2 3\n4,5,6\n' > "$dir/a"; printf '1 2 3 4\n' > "$dir/b" ;;
    bz2) printf '1 2 3\n4 5 6\n' | bzip2 -c > "$dir/a" ;;
    csv) printf 'x,y,z\n0,0,1\n1,2,3\n' > "$dir/a"; printf '0,0,0\n' > "$dir/b" ;;
    yaml) printf 'waypoints:\n  - [0, 0, 1]\n' > "$dir/a"; printf -- '- [1, 2, 3]\n' > "$dir/b" ;;
  esac
}

binary="$out/fuzz_readers"
# Rebuild only when a source is newer than the binary.
if [ ! -x "$binary" ] || [ -n "$(find "${sources[@]}" include/c3to framework/io -newer "$binary" -print -quit)" ]; then
  echo "fuzz.sh: compiling $binary"
  clang++ "${flags[@]}" "${sources[@]}" -o "$binary" -lyaml-cpp -lbz2 -llzf
fi

status=0
for target in "${targets[@]}"; do
  case "$target" in pcd|ply|xyz|bz2|csv|yaml) ;; *) echo "fuzz.sh: unknown target '$target'" >&2; exit 2 ;; esac
  corpus="$out/corpus_$target"
  seed "$corpus" "$target"
  mkdir -p "$out/$target"
  echo "fuzz.sh: $target for ${seconds}s"
  if ! C3TO_FUZZ_TARGET=$target "$binary" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=1024 -timeout=5 \
       -artifact_prefix="$out/$target/" "$corpus" >"$out/$target.log" 2>&1; then
    echo "fuzz.sh: $target FOUND A BUG, see $out/$target.log and $out/$target/" >&2
    tail -40 "$out/$target.log" >&2
    status=1
  else
    grep -E "^#[0-9]+.*DONE|Done [0-9]+ runs" "$out/$target.log" | tail -1 || true
  fi
done
exit $status
