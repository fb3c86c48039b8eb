#!/usr/bin/env bash
# The ROS nodes on a real ROS graph: a roscore on a free local port, the nodes as separate
# processes and the simulated vehicle (c3to_sim_node) flying a shipped scenario.
#
#   ros_graph_test.sh flight     BIN SOURCE WORK [PIPELINE [prior|none [changes|files]]]
#                                                 two processes (mapping + planner on the mapping
#                                                 node's field changes, or with `files` on snapshot
#                                                 files): trajectories arrive, are continuous,
#                                                 collision-free against the ground truth, changes
#                                                 were applied (a snapshot reloaded);
#                                                 the recorded bag replayed by `c3to replay` agrees
#                                                 with `c3to fly`; SIGINT stops both nodes in 1 s.
#                                                 With `prior` (a SIREN with a voxel teacher) the
#                                                 field starts from the scenario's prior map, as
#                                                 the paper's does (`c3to survey`; `c3to fly
#                                                 --prior-survey` alike)
#   ros_graph_test.sh malformed  BIN SOURCE WORK   one process: every kind of malformed message is
#                                                 logged once and dropped, the planner keeps planning,
#                                                 SIGINT stops it in 1 s
#   ros_graph_test.sh stale      BIN SOURCE WORK   one process, one scan at take-off and no more:
#                                                 the vehicle flies, then brakes once the map is
#                                                 older than ~max_snapshot_age_s
set -euo pipefail
mode=$1 bin=$2 source=$3 work=$4
pipeline=${5:-$source/examples/pipelines/flight_octomap.yaml}
prior=${6:-}
transport=${7:-changes}
rm -rf "$work" && mkdir -p "$work"
cd "$work"
py=/usr/bin/python3

port=$($py -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/ros_log
export C3TO_PLUGIN_PATH=
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -n 30 "$f" >&2; done; exit 1; }

roscore -p "$port" > roscore.log 2>&1 &
pids+=($!)

# SIGINT to a node: it must exit within a second, with status 0.
stop_within_a_second() {
  local pid=$1 name=$2
  local begin end
  begin=$(date +%s.%N)
  kill -INT "$pid"
  local status=0
  wait "$pid" || status=$?
  end=$(date +%s.%N)
  local took
  took=$($py -c "print(round($end - $begin, 3))")
  echo "$name stopped $took s after SIGINT (exit status $status)"
  $py -c "import sys; sys.exit(0 if $took <= 1.0 else 1)" || fail "$name took $took s to stop after SIGINT"
  [ "$status" -eq 0 ] || fail "$name exited with status $status after SIGINT"
}

scenario=$source/examples/scenarios/s1_corridor_one_obstacle.yaml
lidar_rate=2  # scans per second, here and in `c3to fly` (the default is 10): each one costs replay and fly a map update

if [ "$mode" = flight ]; then
  fly_pipeline=$pipeline fly_survey=0
  if [ "$prior" = prior ]; then
    # The prior map surveyed into the field and its teacher (a SIREN's TorchScript, its voxel
    # teacher's map), and a pipeline that starts from them.
    survey_spacing=2
    "$bin/c3to" survey --pipeline "$pipeline" --scenario "$scenario" --spacing $survey_spacing -o "$work/prior_field.pt" \
      --teacher-output "$work/prior_teacher.c3vox" > survey.log 2>&1 || fail "c3to survey failed"
    $py - "$pipeline" "$work" <<'EOF' || fail "cannot write the prior's pipeline"
import sys, yaml
pipeline, work = sys.argv[1:3]
p = yaml.safe_load(open(pipeline))
p["field"]["params"]["model"] = f"{work}/prior_field.pt"
p["field"]["teacher"].setdefault("params", {})["map_file"] = f"{work}/prior_teacher.c3vox"
yaml.safe_dump(p, open(f"{work}/prior_pipeline.yaml", "w"))
EOF
    pipeline=$work/prior_pipeline.yaml fly_survey=$survey_spacing
  fi
  planner_field=changes
  [ "$transport" = files ] && planner_field=snapshots
  "$bin/c3to_mapping_node" _pipeline:="$pipeline" _transport:=$transport _snapshot_dir:="$work/snapshots" \
    _snapshot_period_s:=1.0 > mapping.log 2>&1 &
  mapping=$!
  pids+=($mapping)
  "$bin/c3to_planner_node" _pipeline:="$pipeline" _field:=$planner_field _rate_hz:=2.0 > planner.log 2>&1 &
  planner=$!
  pids+=($planner)
  # The simulated vehicle waits for one subscriber to its clouds: the mapping node.
  timeout 120 "$bin/c3to_sim_node" _scenario:="$scenario" _summary:="$work/sim.json" _bag:="$work/flight.bag" \
    _max_time_s:=45 _lidar_rate_hz:=$lidar_rate > sim.log 2>&1 || fail "c3to_sim_node failed or timed out"
  kill -0 "$planner" 2>/dev/null || fail "the planner node died"
  kill -0 "$mapping" 2>/dev/null || fail "the mapping node died"
  stop_within_a_second "$planner" c3to_planner_node
  stop_within_a_second "$mapping" c3to_mapping_node
  cat sim.json
  $py - "$work/sim.json" "$transport" <<'EOF' || fail "the closed loop's checks"
import json, sys
s = json.load(open(sys.argv[1]))
transport = sys.argv[2]
problems = []
def check(ok, what):
    if not ok: problems.append(what)
check(s["trajectories"] >= 5, f"only {s['trajectories']} trajectories arrived")
check(0 <= s["first_trajectory_s"] <= 20, f"the first trajectory came after {s['first_trajectory_s']} s (bound 20 s)")
check(s["max_trajectory_gap_s"] <= 5, f"{s['max_trajectory_gap_s']} s between two trajectories (bound 5 s)")
# A switch to a braking manoeuvre keeps the acceleration along the path (jerk-limited) but not
# its part across it (the plan's curvature), so only position and velocity are bounded (every
# switch counts, braking ones too).
check(s["max_position_jump_m"] <= 0.05, f"a position jump of {s['max_position_jump_m']} m between plans")
check(s["max_velocity_jump"] <= 0.3, f"a velocity jump of {s['max_velocity_jump']} m/s between plans")
r = s["robot_radius_m"]
# A trajectory's tail may cross an obstacle the map has not seen yet (replanned before it gets
# there); what is flown before the next plan, each trajectory's first second, must not.
check(s["min_first_second_clearance_m"] >= r, f"a trajectory's first second comes {s['min_first_second_clearance_m']} m from the ground truth (robot radius {r})")
check(s["collision_steps"] == 0 and s["min_vehicle_clearance_m"] >= r, f"the vehicle came {s['min_vehicle_clearance_m']} m close")
check(s["reached_goal"], "the vehicle did not reach the goal")
if transport == "changes":
    applied, full = (int(s["planner"].get(k, "0")) for k in ("field_changes_applied", "field_changes_full"))
    check(full >= 1, "the planner applied no full export")
    check(applied > full, f"the planner applied {applied} messages, {full} of them full exports: no changes between")
else:
    check(int(s["planner"].get("snapshot_reloads", "0")) >= 1, "the planner reloaded no snapshot")
stale = int(s["planner"].get("stale_field", "0"))
if problems and stale:
    print(f"NOTE: the planner braked {stale} times on a map older than ~max_snapshot_age_s: the mapping "
          "node (or the snapshot loads) did not keep up with the sensor (a sanitizer build or a loaded machine?)")
for p in problems: print("FAIL:", p)
sys.exit(1 if problems else 0)
EOF
  [ -s flight.bag ] || fail "no bag was written"
  # The recorded flight through the same pipeline, offline, against `c3to fly` of the scenario.
  echo "replay begins $(date +%T)"
  "$bin/c3to" replay flight.bag --pipeline "$pipeline" --scenario "$scenario" --out replay > replay.log 2>&1 ||
    fail "c3to replay failed"
  echo "fly begins $(date +%T)"
  "$bin/c3to" fly --pipeline "$fly_pipeline" --scenario "$scenario" --out fly --no-plots --lidar-rate "$lidar_rate" \
    --prior-survey "$fly_survey" > fly.log 2>&1 || fail "c3to fly failed"
  $py - replay/flight.json fly/flight.json <<'EOF' || fail "the replay against c3to fly"
import json, sys
replay, fly = (json.load(open(f)) for f in sys.argv[1:3])
problems = []
def check(ok, what):
    if not ok: problems.append(what)
for key in ("success", "collisions", "plans", "plans_failed", "distance_m", "time_s", "min_clearance_m"):
    print(f"{key:16s} replay {replay[key]!s:>10}   fly {fly[key]!s:>10}")
check(replay["success"] and fly["success"], "both must reach the goal")
check(replay["collisions"] == 0 and fly["collisions"] == 0, "both must be collision-free")
check(replay["plans"] >= 5 and replay["plans_failed"] <= 0.2 * replay["plans"], "the replay's plans mostly succeed")
check(abs(replay["distance_m"] - fly["distance_m"]) <= 0.25 * fly["distance_m"], "flown distances within 25 %")
check(abs(replay["min_clearance_m"] - fly["min_clearance_m"]) <= 0.3, "ground-truth minimum clearances within 0.3 m")
for p in problems: print("FAIL:", p)
sys.exit(1 if problems else 0)
EOF
  if [ "$transport" = changes ]; then
    # Each applied message's size and time, for the record (docs/ros.md quotes them).
    $py - planner.log <<'EOF' || true
import re, statistics, sys
rows = [(m.group(1), int(m.group(2)), float(m.group(3))) for m in
        re.finditer(r"applied (a full export|changes) r\d+ -> r\d+ \((\d+) bytes\) in ([0-9.]+) ms", open(sys.argv[1]).read())]
for kind in ("changes", "a full export"):
    xs = [r for r in rows if r[0] == kind]
    if not xs: continue
    ms = sorted(r[2] for r in xs); size = sorted(r[1] for r in xs)
    p95 = ms[min(len(ms) - 1, int(round(0.95 * (len(ms) - 1))))]
    print(f"applied {kind}: {len(xs)} messages, median {statistics.median(ms):.1f} ms, p95 {p95:.1f} ms, "
          f"median {statistics.median(size):.0f} bytes, largest {size[-1]} bytes")
EOF
  fi
  echo "PASS: flight"
elif [ "$mode" = malformed ]; then
  "$bin/c3to_planner_node" _pipeline:="$pipeline" _field:=in_process _rate_hz:=2.0 > planner.log 2>&1 &
  planner=$!
  pids+=($planner)
  timeout 90 "$bin/c3to_sim_node" _scenario:="$scenario" _summary:="$work/sim.json" _mode:=malformed _max_time_s:=4 \
    > sim.log 2>&1 || fail "c3to_sim_node failed or timed out"
  kill -0 "$planner" 2>/dev/null || fail "the planner node died on malformed messages"
  stop_within_a_second "$planner" c3to_planner_node
  cat sim.json
  # Each kind of problem once in the log, though each was sent twice.
  for problem in "cloud dropped: the cloud has no 'z' field" "cloud dropped: the cloud is empty" \
                 "cloud dropped: all 2 points are NaN" "cloud dropped: frame 'elsewhere'" \
                 "global path dropped: frame 'elsewhere'" "global path dropped: pose 12 is in frame 'elsewhere'" \
                 "odometry dropped: stamp" "odometry dropped: a position, orientation or velocity value is not finite"; do
    count=$(grep -cF "$problem" planner.log || true)
    [ "$count" -eq 1 ] || fail "'$problem' logged $count times, expected once"
  done
  $py - "$work/sim.json" <<'EOF' || fail "the planner after malformed messages"
import json, sys
s = json.load(open(sys.argv[1]))
p = s["planner"]
problems = []
if s["trajectories"] < 1: problems.append("no trajectory after the malformed messages")
# Each malformed message was sent twice. (Under load the planner may also drop a good cloud
# whose odometry it has not read yet: at least, for clouds.)
expected = {"dropped cloud": 8, "dropped global path": 4, "dropped odometry": 4}
for key, n in expected.items():
    got = int(p.get(key, "0"))
    if got < n or (key != "dropped cloud" and got != n): problems.append(f"diagnostics '{key}' = {got}, expected {n}")
for x in problems: print("FAIL:", x)
sys.exit(1 if problems else 0)
EOF
  echo "PASS: malformed"
elif [ "$mode" = stale ]; then
  # One scan at take-off, then none: the map is fresh for 2.5 s (room for the first scan to reach the
  # field on a loaded machine), then too old to fly on.
  "$bin/c3to_planner_node" _pipeline:="$pipeline" _field:=in_process _rate_hz:=2.0 _max_snapshot_age_s:=2.5 \
    > planner.log 2>&1 &
  planner=$!
  pids+=($planner)
  timeout 90 "$bin/c3to_sim_node" _scenario:="$scenario" _summary:="$work/sim.json" _max_time_s:=5 \
    _lidar_rate_hz:=0.01 > sim.log 2>&1 || fail "c3to_sim_node failed or timed out"
  stop_within_a_second "$planner" c3to_planner_node
  cat sim.json
  grep -qF "the field snapshot reflects no scan of the last 2.5 s (~max_snapshot_age_s); braking" planner.log ||
    fail "the planner did not say why it brakes"
  $py - "$work/sim.json" <<'EOF' || fail "the planner on a stale map"
import json, sys
s = json.load(open(sys.argv[1]))
p = s["planner"]
problems = []
if s["trajectories"] < 2: problems.append(f"{s['trajectories']} trajectories: expected plans, then a braking one")
if p.get("status") != "stale_field": problems.append(f"planner status {p.get('status')}, expected stale_field")
if int(p.get("stale_field", "0")) < 1: problems.append("no plan counted as stale_field")
if s["reached_goal"] or s["collision_steps"] != 0: problems.append("the vehicle must stop short, collision-free")
for x in problems: print("FAIL:", x)
sys.exit(1 if problems else 0)
EOF
  echo "PASS: stale"
else
  echo "usage: $0 flight|malformed|stale BIN SOURCE WORK" >&2
  exit 2
fi
