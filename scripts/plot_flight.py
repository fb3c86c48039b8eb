#!/usr/bin/python3
"""Plots of one `c3to fly` output directory: top_view.png (ground truth, flown path, planned
segments, local windows), clearance.png (ground-truth clearance over time with the robot radius)
and loop_time.png (planning loop-time histogram). Run with /usr/bin/python3 (Debian's
python3-matplotlib): /usr/bin/python3 scripts/plot_flight.py DIR
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402


def read_flight(directory):
    flight = json.loads((directory / "flight.json").read_text())
    world = json.loads((directory / "world.json").read_text())
    plans = [json.loads(line) for line in (directory / "plans.jsonl").read_text().splitlines() if line.strip()]
    with open(directory / "flight.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return flight, world, plans, rows


def draw_world(ax, world, height):
    """Primitives cut at the flight's height, seen from above; unmapped ones hatched."""
    for p in world["primitives"]:
        style = dict(facecolor="0.55", edgecolor="0.25", linewidth=0.8)
        if not p.get("mapped", True):
            style.update(facecolor="#e8a0a0", edgecolor="#a02020", hatch="//")
        if p["type"] == "cylinder":
            c = p["centre"]
            if abs(height - c[2]) <= p["height"] / 2:
                ax.add_patch(Circle((c[0], c[1]), p["radius"], **style))
        elif p["type"] == "sphere":
            c, r = p["centre"], p["radius"]
            if abs(height - c[2]) < r:
                ax.add_patch(Circle((c[0], c[1]), math.sqrt(r * r - (height - c[2]) ** 2), **style))
        elif p["type"] == "box":
            c, s = p["centre"], p["size"]
            if abs(height - c[2]) <= s[2] / 2:
                ax.add_patch(Rectangle((c[0] - s[0] / 2, c[1] - s[1] / 2), s[0], s[1], **style))
            else:  # below or above the flight height: outline only
                ax.add_patch(Rectangle((c[0] - s[0] / 2, c[1] - s[1] / 2), s[0], s[1], fill=False,
                                       edgecolor="0.5", linestyle=":"))


def draw_ground_truth_slice(ax, world):
    """A mesh or OctoMap ground truth: its signed distance on a level grid (world.json), solid
    where it is negative."""
    cut = world.get("ground_truth_slice")
    if not cut:
        return
    nx, ny, step = cut["nx"], cut["ny"], cut["step"]
    x = [cut["min"][0] + i * step for i in range(nx)]
    y = [cut["min"][1] + j * step for j in range(ny)]
    d = [cut["distance"][j * nx:(j + 1) * nx] for j in range(ny)]
    ax.contourf(x, y, d, levels=[-1e9, 0.0], colors=["0.55"])
    ax.contour(x, y, d, levels=[0.0], colors=["0.25"], linewidths=0.8)


def top_view(directory, flight, world, plans, rows):
    xs = [float(r["x"]) for r in rows]
    ys = [float(r["y"]) for r in rows]
    height = sum(float(r["z"]) for r in rows) / max(len(rows), 1)
    fig, ax = plt.subplots(figsize=(10, 6))
    draw_world(ax, world, height)
    draw_ground_truth_slice(ax, world)
    path = world["global_path"]
    ax.plot([w[0] for w in path], [w[1] for w in path], "k--", linewidth=0.8, label="global path")
    for i, plan in enumerate(plans):
        window = plan["window"]
        lo, hi = window["min"], window["max"]
        ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], fill=False, edgecolor="#7fa7d9",
                               linewidth=0.4, alpha=0.5, label="local windows" if i == 0 else None))
        samples = plan["samples"]
        if samples:
            color = "#2ca02c" if plan["success"] else "#d62728"
            ax.plot([s[1] for s in samples], [s[2] for s in samples], color=color, linewidth=0.6, alpha=0.6,
                    label=("planned segments" if plan["success"] else None) if i == 0 else None)
    ax.plot(xs, ys, color="#1f77b4", linewidth=2.0, label="flown path")
    ax.plot(xs[:1], ys[:1], "o", color="#1f77b4")
    goal = flight["goal"]
    ax.plot(goal[0], goal[1], "*", color="#ff7f0e", markersize=14, label="goal")
    ax.set_aspect("equal")
    # The whole mission: the flown path, every global path waypoint and the goal, 1.5 m round them
    # (a flight that stalls early still shows where its path went).
    margin = 1.5
    view_x = xs + [w[0] for w in path] + [goal[0]]
    view_y = ys + [w[1] for w in path] + [goal[1]]
    ax.set_xlim(min(view_x) - margin, max(view_x) + margin)
    ax.set_ylim(min(view_y) - margin, max(view_y) + margin)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    status = "success" if flight["success"] else "FAILED"
    ax.set_title(f"{flight['scenario']} seed {flight['seed']}: {flight['status']} ({status}), "
                 f"{flight['plans']} plans, min clearance {flight['min_clearance_m']:.2f} m\n"
                 f"top view, obstacles cut at z = {height:.1f} m; hatched: not in the prior map", fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(directory / "top_view.png", dpi=120)
    plt.close(fig)


def clearance(directory, flight, rows):
    t = [float(r["t"]) for r in rows]
    c = [float(r["clearance"]) for r in rows]
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(t, c, label="ground-truth clearance")
    ax.axhline(flight["robot_radius_m"], color="#d62728", linestyle="--", label="robot radius")
    braking = [ti for ti, r in zip(t, rows) if r["braking"] == "1"]
    if braking:
        ax.plot(braking, [flight["robot_radius_m"]] * len(braking), "|", color="#9467bd", label="braking")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("clearance (m)")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=8)
    ax.set_title(f"clearance: min {flight['min_clearance_m']:.3f} m, mean {flight['mean_clearance_m']:.3f} m")
    fig.tight_layout()
    fig.savefig(directory / "clearance.png", dpi=120)
    plt.close(fig)


def loop_time(directory, flight, plans):
    times = [p["loop_time_ms"] for p in plans]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.hist(times, bins=30, color="#1f77b4")
    stats = flight["loop_time_ms"]
    ax.axvline(stats["median"], color="k", linestyle="--", label=f"median {stats['median']:.2f} ms")
    ax.axvline(stats["p95"], color="#d62728", linestyle=":", label=f"p95 {stats['p95']:.2f} ms")
    ax.set_xlabel("planning loop time (ms)")
    ax.set_ylabel("plans")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(directory / "loop_time.png", dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: /usr/bin/python3 plot_flight.py DIR")
    directory = Path(sys.argv[1])
    flight, world, plans, rows = read_flight(directory)
    top_view(directory, flight, world, plans, rows)
    clearance(directory, flight, rows)
    loop_time(directory, flight, plans)


if __name__ == "__main__":
    main()
