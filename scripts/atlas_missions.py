#!/usr/bin/python3
"""Writes the Atlas door-to-door missions (examples/scenarios/real_maps/atlas_*.yaml).

The Atlas map (Atlas_8_puertas_02.bt, OctoMap 0.2 m) is probed on its ground floor at z = 1 m
with `c3to probe` (the OctoMap field's distance). On that slice:
  * the flyable space is where the map's distance is at least the vehicle's planning radius
    (robot radius + one voxel of map error) plus a slack;
  * a room is a connected part of the space wider than a door (distance >= ROOM_DISTANCE), its
    anchor the point farthest from the walls;
  * a mission joins the anchors of two rooms of one flyable part whose clearance-weighted path
    passes a narrow place (a door: distance < DOOR_DISTANCE on the way);
  * one or two obstacles the map does not hold (mapped: false; S2's pole and cabinet) stand on
    the global path c3to's global planner plans on the map (`c3to plan` writes it), where it runs
    along a corridor (map distance >= CORRIDOR_MIN), away from start, goal and each other, each
    leaving a passage on both sides.
The choice is seeded and depends only on the map, not on any flight.

  /usr/bin/python3 scripts/atlas_missions.py --c3to build/bin/c3to --data ../shared/data \
      --out examples/scenarios/real_maps
"""
import argparse
import heapq
import os
import subprocess
import tempfile

import numpy as np
import scipy.ndimage as nd

ROBOT_RADIUS = 0.2      # m: a small indoor quadrotor; the map's doors leave it ~0.3-0.45 m
FLYABLE = 0.35          # m of map distance: planning radius 0.3 (voxel pipeline) + 0.05 m slack
ROOM_DISTANCE = 0.7     # m: wider than any door of the map, so doors separate rooms
DOOR_DISTANCE = 0.55    # m: a passage this narrow on the way counts as a door
CORRIDOR_MIN = 1.0      # m: an obstacle needs 1.0 m to the walls (0.2 m pole: 0.8 m passages)
STEP = 0.1              # m: slice spacing
Z = 1.0                 # m: the ground floor's flight height (floor at z ~ 0, ceiling ~ 4 m)


def probe(c3to, data):
    with tempfile.TemporaryDirectory(prefix="atlas_probe_") as out:
        return read_slice(c3to, data, os.path.join(out, "slice.csv"))


def read_slice(c3to, data, csv):
    subprocess.run([c3to, "probe", "--field", "octomap_field",
                    "--param", "map_file=" + os.path.join(data, "Atlas_8_puertas_02.bt"),
                    "--param", "max_edt_memory_mb=4000", "--slice", "z=%g" % Z, "--step", str(STEP),
                    "--min", "190", "-70", str(Z), "--max", "212", "101", str(Z), "--no-plot",
                    "-o", csv], check=True, stdout=subprocess.DEVNULL)
    xyz = np.genfromtxt(csv, delimiter=",", skip_header=1, usecols=(0, 1, 3))
    status = np.genfromtxt(csv, delimiter=",", skip_header=1, usecols=(7,), dtype=str)
    xs, ys = np.unique(xyz[:, 0]), np.unique(xyz[:, 1])
    shape = (len(ys), len(xs))
    return xs, ys, xyz[:, 2].reshape(shape), (status == "observed").reshape(shape)


def clearance_paths(free, dist, source):
    """Dijkstra from `source` over 8-connected free cells; a step costs its length times
    1 + 2 (1 - distance)+, so paths keep to the middle of rooms and corridors."""
    ny, nx = free.shape
    cost = 1.0 + 2.0 * np.clip(1.0 - dist, 0.0, None)
    best = np.full(free.shape, np.inf)
    parent = np.full(free.shape + (2,), -1, dtype=np.int32)
    best[source] = 0.0
    heap = [(0.0, source)]
    moves = [(dy, dx, np.hypot(dy, dx)) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if dy or dx]
    while heap:
        d, (j, i) = heapq.heappop(heap)
        if d > best[j, i]:
            continue
        for dy, dx, length in moves:
            b, a = j + dy, i + dx
            if 0 <= b < ny and 0 <= a < nx and free[b, a]:
                nd_ = d + length * STEP * 0.5 * (cost[j, i] + cost[b, a])
                if nd_ < best[b, a]:
                    best[b, a] = nd_
                    parent[b, a] = (j, i)
                    heapq.heappush(heap, (nd_, (b, a)))
    return best, parent


def trace(parent, goal):
    cells = [goal]
    while tuple(parent[cells[-1]]) != (-1, -1):
        cells.append(tuple(parent[cells[-1]]))
    return cells[::-1]


def planned_path(c3to, pipeline, data, start, goal):
    """The global path c3to's own global planner finds on the map (as a flight's first plan
    does), from `c3to plan` on the goal-only mission without its obstacles; None when none."""
    with tempfile.TemporaryDirectory(prefix="atlas_plan_") as out:
        return plan_in(c3to, pipeline, data, start, goal, out)


def plan_in(c3to, pipeline, data, start, goal, out):
    scenario = os.path.join(out, "mission.yaml")
    with open(scenario, "w") as f:
        f.write("name: candidate\nstart: [%.2f, %.2f, %.1f]\ngoal: [%.2f, %.2f, %.1f]\n" % (*start, Z, *goal, Z))
        f.write("ground_truth_file: %s\nrobot_radius: %.1f\nworld: []\n"
                % (os.path.join(data, "Atlas_8_puertas_02.bt"), ROBOT_RADIUS))
    run = subprocess.run([c3to, "plan", "--pipeline", pipeline, "--scenario", scenario, "--out",
                          os.path.join(out, "plan")], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    csv = os.path.join(out, "plan", "global_path.csv")
    if run.returncode not in (0, 1) or not os.path.exists(csv):
        return None
    return np.atleast_2d(np.genfromtxt(csv, delimiter=",", skip_header=1))


def place_obstacles(waypoints, dist, xs, ys, rng, ends):
    """Up to two obstacles on the planned path where it runs along a corridor, 3 m from its
    ends and 5 m apart: the path the vehicle is given runs through them."""
    points = []
    for a, b in zip(waypoints, waypoints[1:]):
        n = max(1, int(np.linalg.norm(b - a) / STEP))
        points += [a + (b - a) * t for t in np.arange(n) / n]
    placed = []
    for k in rng.permutation(len(points)):
        p = points[k][:2]
        i, j = int(round((p[0] - xs[0]) / STEP)), int(round((p[1] - ys[0]) / STEP))
        if not (0 <= j < dist.shape[0] and 0 <= i < dist.shape[1]) or dist[j, i] < CORRIDOR_MIN:
            continue
        if min(np.linalg.norm(p - e) for e in ends) < 3.0:
            continue
        if any(np.linalg.norm(p - q["xy"]) < 5.0 for q in placed):
            continue
        placed.append({"xy": p, "kind": "cylinder" if len(placed) % 2 == 0 else "box"})
        if len(placed) == 2:
            break
    return placed


def obstacle_yaml(o):
    x, y = o["xy"]
    if o["kind"] == "cylinder":
        return "  - {type: cylinder, centre: [%.2f, %.2f, 1.5], radius: 0.2, height: 3.0, mapped: false}" % (x, y)
    return "  - {type: box, centre: [%.2f, %.2f, 1.0], size: [0.4, 0.5, 2.0], mapped: false}" % (x, y)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--c3to", required=True)
    ap.add_argument("--data", required=True, help="the folder holding Atlas_8_puertas_02.bt")
    ap.add_argument("--out", required=True)
    ap.add_argument("--pipeline", default=os.path.join(os.path.dirname(__file__), "..", "examples", "pipelines",
                                                       "flight_voxel.yaml"),
                    help="the pipeline whose global planner plans each mission's path (the voxel one: its "
                         "planning radius is the largest of the flight pipelines')")
    ap.add_argument("--missions", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)

    xs, ys, dist, observed = probe(args.c3to, args.data)
    free = observed & (dist >= FLYABLE)
    parts, _ = nd.label(free, structure=np.ones((3, 3)))
    rooms, n_rooms = nd.label(observed & (dist >= ROOM_DISTANCE), structure=np.ones((3, 3)))
    anchors = []
    for r in range(1, n_rooms + 1):
        cells = np.argwhere(rooms == r)
        if len(cells) * STEP * STEP < 2.0:   # a room of at least 2 m^2 of open floor
            continue
        j, i = cells[np.argmax(dist[cells[:, 0], cells[:, 1]])]
        anchors.append((int(j), int(i)))
    rng.shuffle(anchors)

    missions, used, pairs = [], {}, set()
    for s in anchors:
        if len(missions) == args.missions:
            break
        if used.get(s, 0) >= 3:
            continue
        best, parent = clearance_paths(free, dist, s)
        goals = [g for g in anchors if g != s and parts[g] == parts[s] and np.isfinite(best[g])
                 and used.get(g, 0) < 3 and (g, s) not in pairs]
        rng.shuffle(goals)
        for g in goals:
            path = trace(parent, g)
            length = sum(np.hypot(*(np.subtract(a, b))) for a, b in zip(path, path[1:])) * STEP
            narrowest = min(dist[c] for c in path)
            if not (12.0 <= length <= 45.0 and narrowest < DOOR_DISTANCE):
                continue
            ends = [np.array([xs[s[1]], ys[s[0]]]), np.array([xs[g[1]], ys[g[0]]])]
            waypoints = planned_path(args.c3to, args.pipeline, args.data, ends[0], ends[1])
            if waypoints is None or len(waypoints) < 2:
                continue
            obstacles = place_obstacles(waypoints, dist, xs, ys, rng, ends)
            if not obstacles:
                continue
            missions.append((s, g, length, narrowest, obstacles))
            pairs.add((s, g))
            used[s] = used.get(s, 0) + 1
            used[g] = used.get(g, 0) + 1
            break

    os.makedirs(args.out, exist_ok=True)
    for n, (s, g, length, narrowest, obstacles) in enumerate(missions, 1):
        name = "atlas_doors_%02d" % n
        with open(os.path.join(args.out, name + ".yaml"), "w") as f:
            f.write("# Written by scripts/atlas_missions.py --seed %d (do not edit by hand).\n" % args.seed)
            f.write("name: %s\n" % name)
            f.write("description: >-\n")
            f.write("  Atlas building (Atlas_8_puertas_02.bt), ground floor: goal only from one room to another\n")
            f.write("  through a door (%.2f m of map clearance at its narrowest on the way), a path of about\n" % narrowest)
            f.write("  %.0f m, with %d obstacle(s) the map does not hold standing in a corridor on the way. The\n" % (length, len(obstacles)))
            f.write("  map and the obstacles are the ground truth; the prior map is the map alone. Set C3TO_DATA\n")
            f.write("  to the folder that holds Atlas_8_puertas_02.bt.\n")
            f.write("start: [%.2f, %.2f, %.1f]\n" % (xs[s[1]], ys[s[0]], Z))
            f.write("goal: [%.2f, %.2f, %.1f]\n" % (xs[g[1]], ys[g[0]], Z))
            f.write("ground_truth_file: ${C3TO_DATA}/Atlas_8_puertas_02.bt\n")
            f.write("robot_radius: %.1f\n" % ROBOT_RADIUS)
            f.write("world:\n")
            for o in obstacles:
                f.write(obstacle_yaml(o) + "\n")
        print("%s: %.1f m, narrowest %.2f m, %d obstacles" % (name, length, narrowest, len(obstacles)))
    if len(missions) < args.missions:
        raise SystemExit("only %d of %d missions found" % (len(missions), args.missions))


if __name__ == "__main__":
    main()
