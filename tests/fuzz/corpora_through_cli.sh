#!/usr/bin/env bash
# The fuzzers' corpora (scripts/fuzz.sh) through the command line a user runs: every file the
# point-cloud fuzzers kept is given to `c3to info`, every path file to a scenario's
# global_path_file through `c3to probe`. Each must end with exit 0 (read) or exit 2 with a
# message naming the file: never a crash (a signal), a hang (timeout's 124) or another code.
#
#   tests/fuzz/corpora_through_cli.sh PATH/TO/c3to FUZZ_DIR [MAX_FILES_PER_CORPUS]
#
# FUZZ_DIR holds corpus_pcd, corpus_ply, ... as scripts/fuzz.sh --out leaves them. The corpora
# grow with every fuzzing run, so at most MAX_FILES_PER_CORPUS (default 800) of each are taken,
# in name order.
set -u
c3to=$(realpath "${1:?usage: corpora_through_cli.sh PATH/TO/c3to FUZZ_DIR [MAX_FILES]}")
fuzz_dir=$(realpath "${2:?usage: corpora_through_cli.sh PATH/TO/c3to FUZZ_DIR [MAX_FILES]}")
max_files=${3:-800}
work=$(mktemp -d "${TMPDIR:-/tmp}/c3to-corpora.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
printf 'x,y,z\n0,0,1\n' >plain.csv
files=0
failures=0

# run FILE ARGS...: `c3to ARGS` must exit 0, or 2 naming FILE.
run() {
  local file=$1 out code
  shift
  files=$((files + 1))
  out=$(timeout 20 "$c3to" "$@" 2>&1)
  code=$?
  if ((code == 0)) || { ((code == 2)) && grep -qF -- "$file" <<<"$out"; }; then return; fi
  failures=$((failures + 1))
  if ((failures <= 20)); then
    printf 'FAIL exit %d: c3to %s\n%s\n' "$code" "$*" "$(head -c 600 <<<"$out" | sed 's/^/  | /')"
  fi
}

corpus_files() {  # the first max_files files of corpus_$1
  local dir=$fuzz_dir/corpus_$1
  [[ -d $dir ]] || { echo "no corpus $dir: run scripts/fuzz.sh --out $fuzz_dir first" >&2; exit 1; }
  find "$dir" -maxdepth 1 -type f | LC_ALL=C sort | head -n "$max_files"
}

for corpus in pcd:pcd ply:ply xyz:xyz bz2:xyz.bz2; do
  name=${corpus%%:*} extension=${corpus#*:}
  while read -r source; do
    file=$name-$(basename "$source").$extension
    ln -sf "$source" "$file"
    run "$file" info "$file"
  done < <(corpus_files "$name")
done

for extension in csv yaml; do
  while read -r source; do
    file=path-$(basename "$source").$extension
    ln -sf "$source" "$file"
    printf 'name: fuzzed\nstart: [0, 0, 1]\nglobal_path_file: %s\nworld: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]\n' \
      "$file" >scenario.yaml
    run "$file" probe --field analytic_field --scenario scenario.yaml --line 0 0 1 1 0 1 -o probe.csv
  done < <(corpus_files "$extension")
done

echo "$((files - failures)) of $files corpus files read or refused naming the file"
((files > 0 && failures == 0))
