#!/usr/bin/env bash
# Hostile and malformed input to the c3to command line must be a clear error: exit 2 and a
# message that names the file or option, the key and what was expected. Never a hang (timeout's
# 124), a crash (a signal: 128 + N) or a silent success.
#
#   tests/cli/hostile_inputs.sh BUILD/bin/c3to SOURCE_DIR
#
# Every case is written into a temporary folder and run with `timeout 20`. Cases that would write
# outputs into a system folder also name a scenario file that does not exist, so that even a
# regression fails on the scenario instead of writing into / or /usr.
set -u

c3to=$(realpath "${1:?usage: hostile_inputs.sh PATH/TO/c3to SOURCE_DIR}")
source_dir=$(realpath "${2:?usage: hostile_inputs.sh PATH/TO/c3to SOURCE_DIR}")
[[ -x $c3to ]] || { echo "not an executable: $c3to"; exit 1; }
pipeline=$source_dir/examples/pipelines/ceres.yaml
scenario=$source_dir/examples/scenarios/s1_corridor_one_obstacle.yaml
work=$(mktemp -d "${TMPDIR:-/tmp}/c3to-hostile.XXXXXX")
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work" || exit 1
missing=$work/no_such_scenario.yaml
failures=0
cases=0

# check NAME CODE NEEDLE... -- ARGS...: runs `c3to ARGS` and expects exit CODE and every NEEDLE
# (a fixed string) in its output (stdout and stderr).
check() {
  local name=$1 want=$2
  shift 2
  local needles=()
  while [[ $# -gt 0 && $1 != -- ]]; do
    needles+=("$1")
    shift
  done
  shift
  cases=$((cases + 1))
  local out code problem=""
  out=$(timeout 20 "$c3to" "$@" 2>&1)
  code=$?
  if ((code == 124)); then
    problem="timed out after 20 s"
  elif ((code >= 128)); then
    problem="killed by signal $((code - 128))"
  elif ((code != want)); then
    problem="exit $code, expected $want"
  else
    for needle in "${needles[@]}"; do
      grep -qF -- "$needle" <<<"$out" || problem+="${problem:+; }no '$needle' in the output"
    done
  fi
  if [[ -n $problem ]]; then
    failures=$((failures + 1))
    printf 'FAIL %s: %s\n  c3to %s\n%s\n' "$name" "$problem" "$*" "$(head -c 2000 <<<"$out" | sed 's/^/  | /')"
  else
    printf 'ok   %s\n' "$name"
  fi
}

# --- YAML bombs ------------------------------------------------------------------------------
# "Billion laughs": ten levels of ten aliases each, 10^10 nodes from a few hundred bytes.
{
  echo 'a: &a [x, x, x, x, x, x, x, x, x, x]'
  previous=a
  for level in b c d e f g h i j; do
    printf '%s: &%s [' "$level" "$level"
    for k in 1 2 3 4 5 6 7 8 9 10; do printf '*%s%s' "$previous" "$([[ $k -lt 10 ]] && echo ', ')"; done
    echo ']'
    previous=$level
  done
} >bomb.yaml
check "alias bomb as --pipeline" 2 "bomb.yaml" "expands to more than 1000000 nodes through aliases" -- \
  plan --pipeline bomb.yaml --out out/plan
check "alias bomb as --scenario" 2 "bomb.yaml" "expands to more than 1000000 nodes through aliases" -- \
  plan --scenario bomb.yaml --out out/plan
check "alias bomb to fly" 2 "bomb.yaml" "expands to more than 1000000 nodes" -- fly --scenario bomb.yaml --out out/fly
# 20 000 levels of [[[[...]]]]: yaml-cpp stops at its own limit with "bad file".
printf '%*s' 20000 '' | tr ' ' '[' >deep.yaml
printf '%*s\n' 20000 '' | tr ' ' ']' >>deep.yaml
check "deep nesting as --pipeline" 2 "deep.yaml" "nests deeper than 256 levels" -- plan --pipeline deep.yaml --out out/plan
check "deep nesting as --scenario" 2 "deep.yaml" "nests deeper than 256 levels" -- plan --scenario deep.yaml --out out/plan
# 300 levels: below yaml-cpp's limit, so c3to's own walk must refuse it.
printf '%*s' 300 '' | tr ' ' '[' >deep300.yaml
printf '%*s\n' 300 '' | tr ' ' ']' >>deep300.yaml
check "300 levels of nesting" 2 "deep300.yaml" "nests deeper than 256 levels" -- validate deep300.yaml --schema-only
# An alias inside its own anchor is a cycle (it crashed the duplicate-key check).
echo 'field: &f {plugin: *f}' >cycle.yaml
check "an alias inside its own anchor" 2 "cycle.yaml" "nests deeper than 256 levels" "its own &anchor" -- \
  validate cycle.yaml --schema-only

# --- malformed and wrong YAML ----------------------------------------------------------------
echo 'field: {plugin: analytic_field' >unclosed.yaml
check "unclosed bracket" 2 "unclosed.yaml:" "malformed YAML" -- validate unclosed.yaml --schema-only
: >empty.yaml
check "empty pipeline" 2 "empty.yaml" "empty" -- plan --pipeline empty.yaml --out out/plan
check "empty scenario" 2 "empty.yaml" "empty" -- plan --scenario empty.yaml --out out/plan
sed 's/^trajectory:/trajectroy:/' "$pipeline" >unknown_key.yaml
check "unknown top-level key" 2 "unknown_key.yaml:" "unknown key 'trajectroy'" "did you mean 'trajectory'" -- \
  validate unknown_key.yaml --schema-only
sed 's/quintic_polynomial/quintik_polynomial/' "$pipeline" >unknown_plugin.yaml
check "unknown plugin name" 2 "unknown_plugin.yaml:" "trajectory.plugin" "unknown trajectory 'quintik_polynomial'" -- \
  validate unknown_plugin.yaml --schema-only
sed 's/^start: .*/start: [.nan, 0.0, 1.5]/' "$scenario" >nan_start.yaml
grep -q '^start: \[.nan' nan_start.yaml || echo "FAIL: the NaN case did not replace the scenario's start"
check "NaN in a scenario's start" 2 "nan_start.yaml:" "'start[0]' must be a finite number" -- \
  plan --scenario nan_start.yaml --out out/plan

# --- directories where a file is expected ----------------------------------------------------
mkdir -p a_folder.yaml
check "a directory as --pipeline" 2 "a_folder.yaml is a directory, expected a YAML file" -- \
  plan --pipeline a_folder.yaml --out out/plan
check "a directory as --scenario" 2 "a_folder.yaml is a directory, expected a YAML file" -- \
  plan --scenario a_folder.yaml --out out/plan
check "a directory to validate" 2 "a_folder.yaml is a directory, expected a YAML file" -- validate a_folder.yaml
sed "s#^field: {plugin: analytic_field}#field: {plugin: analytic_field, params: {world_file: $work/a_folder.yaml}}#" "$pipeline" >world_folder.yaml
check "a directory as a pipeline's world_file" 2 "world_folder.yaml:" "a_folder.yaml is a directory, expected a YAML file" -- \
  validate world_folder.yaml

mkdir -p a_folder.csv
printf 'name: folder_path\nstart: [0, 0, 1.5]\nglobal_path_file: a_folder.csv\nworld: []\n' >folder_path.yaml
check "a directory as a scenario's global_path_file" 2 "a_folder.csv: is a directory, expected a file" -- \
  plan --scenario folder_path.yaml --out out/plan

# --- pipeline contents -----------------------------------------------------------------------
sed 's/name: main/name: initial/' "$pipeline" >duplicate_stage.yaml
check "two stages of one name" 2 "duplicate_stage.yaml:" "stages[1].name" "stage name 'initial' is already used" -- \
  validate duplicate_stage.yaml --schema-only
sed 's/{term: coefficient_smoothness, weight: 0.1}/{term: path_length, weight: 2}/' "$pipeline" >duplicate_term.yaml
check "one term twice in a stage" 2 "duplicate_term.yaml:" "stages[1].costs[2].term" "'path_length' is already in stage 'main'" -- \
  validate duplicate_term.yaml --schema-only

# --- numeric options -------------------------------------------------------------------------
# fly's options are checked while parsing, before the (slow) embedded flight starts.
check "fly --seed -1" 2 "--seed" "2^63 - 1" "'-1'" -- fly --seed -1 --out out/fly
check "fly --seed beyond 2^64" 2 "--seed" "2^63 - 1" -- fly --seed 99999999999999999999 --out out/fly
check "scan --seed -1" 2 "--seed" "2^63 - 1" -- scan --scenario "$scenario" --pose 0,0,1.5 -o out.ply --seed -1
check "fly --max-time 1e308" 2 "--max-time" "(0, 86400]" -- fly --max-time 1e308 --out out/fly
check "fly --max-time 0" 2 "--max-time" "(0, 86400]" "got '0'" -- fly --max-time 0 --out out/fly
# CLI::PositiveNumber printed its upper bound, DBL_MAX, with 309 digits.
out=$(timeout 20 "$c3to" fly --max-time 0 --out out/fly 2>&1)
code=$?
cases=$((cases + 1))
if ((code != 2)) || grep -qE '[0-9]{20}' <<<"$out"; then
  failures=$((failures + 1))
  printf 'FAIL fly --max-time 0: exit %s or a 20+ digit number in the message:\n%s\n' "$code" "$out"
else
  echo "ok   fly --max-time 0 gives a readable range"
fi
check "fly --speed 1e308" 2 "--speed" "(0, 100]" "m/s" -- fly --speed 1e308 --out out/fly
check "plan --speed 1e308" 2 "--speed" "(0, 100]" -- plan --speed 1e308 --out out/plan
check "fly --lidar-noise 1e308" 2 "--lidar-noise" "[0, 10]" -- fly --lidar-noise 1e308 --out out/fly
check "fly --replan-period below the step" 2 "--replan-period" "1e-9" "simulation step is 0.02 s" -- \
  fly --replan-period 1e-9 --out out/fly
check "fly --lidar-rate above one scan per step" 2 "--lidar-rate" "(0, 50]" "0.02 s" -- fly --lidar-rate 1000 --out out/fly
check "plan --repeat above its maximum" 2 "--repeat" "100000" -- plan --repeat 100001 --out out/plan
# A bench file's flight section takes the same ranges as fly's options.
bench_with() {
  printf 'name: b\nmode: fly\n%s\npipelines:\n  - {file: %s}\nscenarios:\n  - {file: %s}\n' "$1" "$pipeline" "$scenario"
}
bench_with 'flight: {max_time_s: 1e308}' >bench_time.yaml
check "bench flight.max_time_s 1e308" 2 "bench_time.yaml:3:22: parameter 'max_time_s' in 'flight'" "(0, 86400], got '1e308'" -- \
  bench bench_time.yaml --out out/bench_time
bench_with 'flight: {replanning_period_s: 1e-9}' >bench_period.yaml
check "bench flight.replanning_period_s below the step" 2 "bench_period.yaml:3:9: flight: 'replanning_period_s' must be" \
  "in [0.02, 3600] (step_s is 0.02 s, at most one plan per step), got 1e-09" -- \
  bench bench_period.yaml --out out/bench_period
bench_with 'flight: {lidar_rate_hz: 1000}' >bench_rate.yaml
check "bench flight.lidar_rate_hz above one scan per step" 2 "flight: 'lidar_rate_hz' must be a finite double in (0, 50]" -- \
  bench bench_rate.yaml --out out/bench_rate
bench_with 'nominal_speed: 1e308' >bench_speed.yaml
check "bench nominal_speed 1e308" 2 "bench_speed.yaml:3:16: 'nominal_speed' must be in (0, 100]" -- \
  bench bench_speed.yaml --out out/bench_speed

# --- outputs ---------------------------------------------------------------------------------
for folder in / /usr /etc /bin /lib; do
  check "plan --out $folder" 2 "--out $folder:" "refusing to write" -- plan --scenario "$missing" --out "$folder"
done
check "fly --out /" 2 "--out /:" "refusing to write" -- fly --scenario "$missing" --out /
# The home folder itself, with HOME pointed at a scratch folder for these commands only.
mkdir -p home
HOME=$work/home check "plan --out \$HOME" 2 "--out $work/home:" "refusing to write" -- plan --scenario "$missing" --out "$work/home"
HOME=$work/home check "plan --out a folder inside \$HOME is fine" 2 "no_such_scenario.yaml: cannot open file" -- \
  plan --scenario "$missing" --out "$work/home/run1"
: >a_file
check "fly --out FILE" 2 "--out a_file: exists and is not a directory" -- fly --scenario "$missing" --out a_file
check "plan --out FILE" 2 "--out a_file: exists and is not a directory" -- plan --out a_file
check "bench --out FILE" 2 "--out a_file: exists and is not a directory" -- bench "$missing" --out a_file
check "fly --out below a file" 2 "--out a_file/run: cannot create the directory" -- fly --scenario "$missing" --out a_file/run
# A folder nobody may write into: a read-only one, or for root (who passes every permission
# check) a sysfs folder, where not even root can create files.
if [[ $(id -u) != 0 ]]; then
  mkdir -p read_only && chmod 555 read_only
  check "fly --out a read-only folder" 2 "--out read_only:" "not writable" -- fly --scenario "$missing" --out read_only
  check "fly --out below a read-only folder" 2 "--out read_only/run: cannot create the directory" -- \
    fly --scenario "$missing" --out read_only/run
elif [[ -d /sys/kernel ]]; then
  check "fly --out a folder root cannot write" 2 "--out /sys/kernel:" "not writable" -- fly --scenario "$missing" --out /sys/kernel
fi
check "scan -o into a missing folder" 2 "-o a_folder.yaml/missing/x.ply" "does not exist" -- \
  scan --scenario "$scenario" --pose 0,0,1.5 -o a_folder.yaml/missing/x.ply
mkdir -p cloud_folder.ply
check "scan -o an existing directory" 2 "-o cloud_folder.ply: is a directory" -- \
  scan --scenario "$scenario" --pose 0,0,1.5 -o cloud_folder.ply
check "map -o into a missing folder" 2 "-o missing_folder/map.bt" "does not exist" -- map cloud.ply -o missing_folder/map.bt
check "map -o below a file" 2 "-o a_file/map.bt" "is not a directory" -- map cloud.ply -o a_file/map.bt
# A map of no point is refused, and nothing is written (its reader would call the file corrupt).
printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n5 0 1\n0 5 1\n' >far.ply
check "map with every point beyond --max-range" 2 "far.ply: none of its 2 points was integrated" -- \
  map far.ply --sensor 0 0 1 --max-range 1 -o empty.bt
[[ -e empty.bt ]] && { echo "FAIL: map with every point dropped wrote empty.bt"; failures=$((failures + 1)); }
# Points beyond OctoMap's key range (+-3276.8 m at 0.1 m) are counted and dropped before the
# octree sees them: with none left, nothing is written.
printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n100000 0 1\n0 100000 1\n' >huge.ply
check "map of points beyond OctoMap's key range" 2 "beyond the octree's key range at its 0.1 m resolution, [-3276.8, 3276.8) m" \
  "huge.ply: none of its 2 points was integrated" -- map huge.ply --sensor 0 0 1 -o huge.bt
[[ -e huge.bt ]] && { echo "FAIL: map beyond the key range left huge.bt"; failures=$((failures + 1)); }

# --- plugins ---------------------------------------------------------------------------------
# A truncated shared library on --plugin-path is skipped with a warning; the command still works.
mkdir -p plugins
head -c 4096 /bin/ls >plugins/truncated.so
check "a truncated .so on --plugin-path" 0 "warning" "truncated.so" "truncated" "schema valid" -- \
  --plugin-path plugins validate "$pipeline" --schema-only

# --- parameter ranges ------------------------------------------------------------------------
# Numbers far past any real use are refused where they are written (file:line:column, key,
# range), by validate --schema-only and by plan alike; a trial plan that fails is a failed job.
sed 's/max_iterations: 50/max_iterations: 0/' "$pipeline" >maxit0.yaml
check "ceres max_iterations 0" 2 "maxit0.yaml:17:" "'max_iterations'" "[1, 1e+06]" "got '0'" -- \
  validate maxit0.yaml --schema-only
sed 's/^robot_radius: 0.3 /robot_radius: 1e308 /' "$pipeline" >radius.yaml
check "robot_radius 1e308" 2 "radius.yaml:12:15: 'robot_radius'" "in [0, 100], got 1e308" -- \
  validate radius.yaml --schema-only
check "plan with robot_radius 1e308" 2 "radius.yaml:12:15: 'robot_radius'" "in [0, 100]" -- \
  plan --pipeline radius.yaml --scenario "$scenario" --out out/radius
sed 's/^start: .*/&\nrobot_radius: 1e308/' "$scenario" >radius_scenario.yaml
check "a scenario's robot_radius 1e308" 2 "radius_scenario.yaml:4:15: 'robot_radius'" "in (0, 100], got 1e308" -- \
  plan --scenario radius_scenario.yaml --out out/radius_scenario
sed 's/size: \[6.0, 6.0, 3.2\]/size: [1e308, 6.0, 3.2]/' "$pipeline" >window.yaml
check "local_window size 1e308" 2 "window.yaml:11:23: 'local_window.size[0]'" "in (0, 1000], got 1e308" -- \
  validate window.yaml --schema-only
sed 's/{term: goal, weight: 10000}/{term: goal, weight: 1e308}/' "$pipeline" >weight.yaml
check "goal weight 1e308" 2 "weight.yaml:29:" "'stages[1].costs[3].weight'" "in (0, 1e+12], got 1e308" -- \
  validate weight.yaml --schema-only
check "plan with goal weight 1e308" 2 "weight.yaml:29:" "'stages[1].costs[3].weight'" -- \
  plan --pipeline weight.yaml --scenario "$scenario" --out out/weight
check "validate --scenario whose trial plan succeeds" 0 "planned once on" ": ok" -- \
  validate "$pipeline" --scenario "$scenario"
# The field's box starts at x = 2, the scenario's start is x = 0: the pipeline is valid, its plan
# fails, and the hint is the box, not unknown_is_free.
sed 's|^field: {plugin: analytic_field}|field: {plugin: analytic_field, params: {bounds_min: [2, -3, 0], bounds_max: [12, 3, 4]}}|' \
  "$pipeline" >bounded.yaml
check "validate --scenario whose trial plan fails" 1 "start_unknown (FAILED)" "outside the field's bounds" -- \
  validate bounded.yaml --scenario "$scenario"
check "plan from outside the field's bounds" 1 "widen the field's bounds" "bounds_min / bounds_max" -- \
  plan --pipeline bounded.yaml --scenario "$scenario" --out out/bounded
grep -q "unknown_is_free" <(timeout 20 "$c3to" plan --pipeline bounded.yaml --scenario "$scenario" --out out/bounded2 2>&1) &&
  { echo "FAIL: the start_unknown hint for a start outside the bounds suggests unknown_is_free"; failures=$((failures + 1)); }
# A plugin file where the search path takes directories is named as a file, from either source.
: >plugin_file.so
check "--plugin-path a file" 0 "plugin path plugin_file.so is a file, expected a directory" "schema valid" -- \
  --plugin-path plugin_file.so validate "$pipeline" --schema-only
C3TO_PLUGIN_PATH=$work/plugin_file.so check "C3TO_PLUGIN_PATH a file" 0 \
  "plugin path $work/plugin_file.so is a file, expected a directory" "schema valid" -- validate "$pipeline" --schema-only

# --- file readers, info and scan -------------------------------------------------------------
# A mesh with a NaN or infinite vertex is corrupt: refused at its line, by info and by map alike.
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n' >nan.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 inf\nf 1 2 3\nf 1 2 4\n' >inf.obj
check "info of an OBJ with a NaN vertex" 2 "nan.obj:3: vertex 3: expected finite coordinates x y z, got 'v nan 1 0'" -- \
  info nan.obj
check "info of an OBJ with an infinite vertex" 2 "inf.obj:4: vertex 4: expected finite coordinates" -- info inf.obj
check "map of an OBJ with a NaN vertex" 2 "nan.obj:3: vertex 3" -- map nan.obj -o nan_obj.bt
[[ -e nan_obj.bt ]] && { echo "FAIL: map of a NaN mesh wrote nan_obj.bt"; failures=$((failures + 1)); }
# A cloud with no finite point has no bounds: info refuses it as map does, for every format.
printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\nnan nan nan\nnan nan nan\nnan nan nan\n' >allnan.pcd
check "info of an all-NaN .pcd" 2 "allnan.pcd: the point cloud holds no finite point (3 points read, 3 non-finite dropped)" -- \
  info allnan.pcd
printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n' >empty.pcd
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n' >empty.ply
printf '# no point\n' >empty.xyz
for f in empty.pcd empty.ply empty.xyz; do
  check "info of an empty ${f#empty}" 2 "$f: the point cloud holds no finite point (0 points read)" -- info "$f"
done
# A sensor inside the S1 pole sees nothing: refused before scanning, and no file is written.
check "scan from inside a pole" 2 "--pose 1.5,0.15,1.5: expected a sensor position in free space" "inside an obstacle" \
  "clearance -0.300 m" "the nearest obstacle is the cylinder at [1.500, 0.150, 2.000]" -- \
  scan --scenario "$scenario" --pose 1.5,0.15,1.5 -o pole.ply
check "depth scan from inside a pole" 2 "--pose 1.5,0.15,1.5,30: expected a sensor position in free space" -- \
  scan --scenario "$scenario" --sensor depth --pose 1.5,0.15,1.5,30 -o pole.pcd
check "scan from the floor's surface" 2 "on the surface of an obstacle" "the plane through" -- \
  scan --scenario "$scenario" --pose 0,0,0 -o floor.ply
[[ -e pole.ply || -e pole.pcd || -e floor.ply ]] && { echo "FAIL: scan from inside an obstacle wrote a file"; failures=$((failures + 1)); }
# From free space with nothing in range: a failed job, and no cloud that info or map would refuse.
check "scan with no return in range" 1 "0 points" "no return: no ray hit an obstacle between 0.2 and 1 m" \
  "wrote nothing to none.ply" -- scan --scenario "$scenario" --pose 0,0,1.5 --max-range 1 -o none.ply
[[ -e none.ply ]] && { echo "FAIL: a scan with no return wrote none.ply"; failures=$((failures + 1)); }
check "scan --max-range below the LiDAR's minimum range" 2 "--max-range 0.1: expected more than the lidar's minimum range 0.2 m" -- \
  scan --scenario "$scenario" --pose 0,0,1.5 --max-range 0.1 -o short.ply
check "a scan reads back with info" 0 "wrote free.ply" -- scan --scenario "$scenario" --pose 0,0,1.5 -o free.ply
check "info of a scan" 0 "free.ply: point cloud" "(0 non-finite)" -- info free.ply
# A scenario's ground_truth_file is what its sensor sees, as in a flight, not its (empty) world list.
corridor=$source_dir/examples/scenarios/building_corridor.yaml
check "scan of a scenario's ground_truth_file" 0 "building.obj: " "triangles" "wrote corridor.ply" -- \
  scan --scenario "$corridor" --pose 1,0,1.2 -o corridor.ply
check "scan from inside a mesh's floor slab" 2 "--pose 1,0,-0.1: expected a sensor position in free space" \
  "inside an obstacle (clearance -0.100 m)" -- scan --scenario "$corridor" --pose 1,0,-0.1 -o slab.ply

# --- map inputs and OctoMap files -----------------------------------------------------------
# A .bt of another tree id is refused by info, by a pipeline's map_file and as a map input.
printf '0 0 1\n2 0 1\n2 0.1 1\n2 0.2 1\n' >wall4.xyz
check "map of a small cloud" 0 "saved wall4.bt" -- map wall4.xyz --sensor 0 0 1 -o wall4.bt
sed 's/^id OcTree$/id ColorOcTree/' wall4.bt >color.bt
sed 's/^id OcTree$/id FooTree/' wall4.bt >foo.bt
check "info of a ColorOcTree .bt" 2 "color.bt: tree id 'ColorOcTree': expected 'OcTree'" -- info color.bt
check "info of a .bt with an unknown tree id" 2 "foo.bt: tree id 'FooTree': expected 'OcTree'" "not a tree type" -- info foo.bt
sed "s#^field: {plugin: analytic_field}.*#field: {plugin: octomap_field, params: {map_file: $work/color.bt}}#" \
  "$pipeline" >pl_color.yaml
check "a pipeline's map_file of a ColorOcTree .bt" 2 "color.bt: tree id 'ColorOcTree': expected 'OcTree'" -- \
  validate pl_color.yaml
check "map of a ColorOcTree .bt" 2 "color.bt: tree id 'ColorOcTree'" -- map color.bt --field voxel_esdf_field -o color.c3vox
# An OctoMap is a map input: its occupied voxels' centres are the points.
check "map of an OctoMap into a voxel map" 0 "occupied voxels of 0.1 m taken as points" "saved wall4.c3vox" -- \
  map wall4.bt --field voxel_esdf_field --sensor 0 0 1 -o wall4.c3vox
# --max-range is the field's max_range too: a return 15 m away is kept by voxel_esdf_field (10 m).
printf '15 0 1\n15 0.1 1\n' >far15.xyz
check "map --max-range lifts the field's max_range" 0 "integrated 2 of 2 points" "0 beyond its maximum range" -- \
  map far15.xyz --field voxel_esdf_field --sensor 0 0 1 --max-range 30 -o far15.c3vox

# --- a fuzzed PLY that Assimp's loader spins on ------------------------------------------------
# Found by tests/fuzz/corpora_through_cli.sh: info (and a mesh ground truth) handed a PLY that the
# project's reader refuses to Assimp, which ran for minutes on its header.
base64 -d >spin.ply <<<"cGx5CmZvcm1hdCBiaW5hcnlfbGl0dGxlX2VuZGlhbiAw/fUKZm9ybWF0IGJpbmFyeV9saXR0bGVfZW5kaWFuIDH19QkKCgsKZm9ybWF0IGJpbmFyeV9saXR0bGVfZW5kaWFuIDEKICAKIG8Acm3/QEB6"
check "info of a fuzzed PLY header" 2 "spin.ply:8: unknown PLY header line" -- info spin.ply
printf 'name: g\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1], [1, 0, 1]]\nground_truth_file: spin.ply\nworld: []\n' >spin_truth.yaml
check "a fuzzed PLY as a scenario's ground truth" 2 "ground_truth_file" "spin.ply:8:" -- \
  plan --scenario spin_truth.yaml --out out_spin

# --- a scenario set up for a pipeline ---------------------------------------------------------
# validate --scenario sets the scenario up as plan does: a generated world, a goal-only path.
check "validate on a generated forest" 0 "planned once on" ": ok" -- \
  validate "$source_dir/examples/pipelines/flight_analytic.yaml" --scenario "$source_dir/examples/scenarios/forest.yaml"
check "validate on a goal-only scenario" 0 ": ok" -- \
  validate "$source_dir/examples/pipelines/flight_analytic.yaml" --scenario "$source_dir/examples/scenarios/s1_goal_only.yaml"
# A scenario whose obstacles are a mesh file: the analytic field serves that ground truth (in
# memory, no world file), as it serves primitives.
check "plan with the analytic field on a mesh scenario" 0 "ok (success)" -- \
  plan --out out_mesh_world --scenario "$source_dir/examples/scenarios/building_corridor.yaml"
check "validate with the analytic field on a mesh scenario" 0 "ground truth (mesh" "planned once on" -- \
  validate "$pipeline" --scenario "$source_dir/examples/scenarios/building_corridor.yaml"
# A scenario with no solid at all gives the analytic field nothing to serve.
printf 'name: empty\nstart: [0, 0, 1.5]\nglobal_path: [[0, 0, 1.5], [3, 0, 1.5]]\nworld: []\n' >no_solid.yaml
check "plan with the analytic field on a scenario without a solid" 2 "ground truth" "has no solid" -- \
  plan --scenario no_solid.yaml --out out/no_solid
# Without a scenario the analytic field has no world: validate says so and passes the pipeline,
# probe asks for one.
check "validate an analytic pipeline without a scenario" 0 "serves a scenario's ground truth; pass --scenario" -- \
  validate "$pipeline"
check "probe an analytic pipeline without a scenario" 2 "analytic_field has no world" "pass --scenario S.yaml" -- \
  probe --pipeline "$pipeline" --line 0 0 1 1 0 1 -o p.csv

echo "$((cases - failures)) of $cases cases passed"
((failures == 0))
