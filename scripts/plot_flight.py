#!/usr/bin/python3
"""Plots of one `c3to fly` output directory: top_view.png (every obstacle's footprint, the flown
path, planned segments, local windows), side_view.png (the same in x-z), view_3d.png (the world
as wireframes, the flown path coloured by its ground-truth clearance), clearance.png (ground-truth
clearance over time with the robot radius) and loop_time.png (planning loop-time histogram). Run
with /usr/bin/python3 (Debian's python3-matplotlib): /usr/bin/python3 scripts/plot_flight.py DIR
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Polygon, Rectangle  # noqa: E402
from matplotlib.transforms import offset_copy  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

# How a primitive is drawn: whether it is in the prior map, and whether its solid reaches the
# heights the vehicle flew at (lowest to highest flown z). An obstacle wholly above or below them
# stays visible, lighter, so a top view never hides what a climb or a descent passed.
STYLES = {
    (True, True): dict(facecolor="0.55", edgecolor="0.25", linewidth=0.8),
    (False, True): dict(facecolor="#e8a0a0", edgecolor="#a02020", linewidth=0.8, hatch="//"),
    (True, False): dict(facecolor="0.88", edgecolor="0.45", linewidth=0.8, linestyle=":"),
    (False, False): dict(facecolor="#f8e0e0", edgecolor="#c06060", linewidth=0.8, linestyle=":", hatch="//"),
}
PLANE_STYLE = dict(facecolor="0.75", edgecolor="0.35", linewidth=0.8, hatch="..")
BESIDE_STYLE = dict(fill=False, edgecolor="0.65", linewidth=0.6, linestyle="--")
BESIDE_MARGIN_M = 1.0  # the side view fills what stands within this of the flown y range
NEARBY_M = 3.0  # the views widen to show obstacles within this of the mission (a corridor's walls)


def style_label(mapped, reaches):
    kind = "obstacle in the prior map" if mapped else "unmapped obstacle (not in the prior map)"
    return kind if reaches else kind + ", wholly above or below the flight"


def read_flight(directory):
    flight = json.loads((directory / "flight.json").read_text())
    world = json.loads((directory / "world.json").read_text())
    plans = [json.loads(line) for line in (directory / "plans.jsonl").read_text().splitlines() if line.strip()]
    with open(directory / "flight.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return flight, world, plans, rows


class Flight:
    """The flown states and the view that frames the whole mission."""

    def __init__(self, flight, world, plans, rows):
        self.flight, self.world, self.plans = flight, world, plans
        self.xyz = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows]).reshape(-1, 3)
        self.clearance = np.array([float(r["clearance"]) for r in rows])
        self.path = np.array(world["global_path"], dtype=float).reshape(-1, 3)
        self.goal = np.array(flight["goal"], dtype=float)
        self.radius = flight["robot_radius_m"]
        self.height = float(self.xyz[:, 2].mean()) if len(self.xyz) else float(self.goal[2])
        flown_z = self.xyz[:, 2] if len(self.xyz) else self.goal[2:]
        self.band = (float(flown_z.min()), float(flown_z.max()))
        # The whole mission: the flown path, every global path waypoint and the goal, 1.5 m round
        # them (a flight that stalls early still shows where its path went).
        points = np.vstack([self.xyz, self.path, self.goal[None, :]])
        self.lo, self.hi = points.min(axis=0) - 1.5, points.max(axis=0) + 1.5
        # Obstacles near the mission widen the view up to NEARBY_M, so that what the planner
        # steered clear of (a corridor's walls beside a straight flight) is in the picture.
        near_lo, near_hi = self.lo - NEARBY_M, self.hi + NEARBY_M
        for _, lo, hi in solids(world):
            if np.all(hi >= near_lo) and np.all(lo <= near_hi):
                self.lo = np.minimum(self.lo, np.maximum(lo, near_lo))
                self.hi = np.maximum(self.hi, np.minimum(hi, near_hi))
        flown_y = self.xyz[:, 1] if len(self.xyz) else self.goal[1:2]
        self.beside = (float(flown_y.min()) - BESIDE_MARGIN_M, float(flown_y.max()) + BESIDE_MARGIN_M)


def solids(world):
    """Every primitive but planes, with its axis-aligned box (lo, hi)."""
    for p in world["primitives"]:
        c = np.array(p.get("centre", [0, 0, 0]), dtype=float)
        if p["type"] == "sphere":
            half = np.full(3, p["radius"])
        elif p["type"] == "cylinder":
            half = np.array([p["radius"], p["radius"], p["height"] / 2])
        elif p["type"] == "box":
            half = np.array(p["size"], dtype=float) / 2
        else:
            continue
        yield p, c - half, c + half


def planes(world):
    return [p for p in world["primitives"] if p["type"] == "plane"]


def reaches(lo, hi, band):
    return lo[2] <= band[1] and hi[2] >= band[0]


def halfplane(rect, a, b, c):
    """The part of the rectangle (u0, v0, u1, v1) where a u + b v + c <= 0 (a plane's solid side
    in a section), as polygon corners: the rectangle clipped against one line."""
    u0, v0, u1, v1 = rect
    corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    side = [a * u + b * v + c for u, v in corners]
    out = []
    for i, (p, s) in enumerate(zip(corners, side)):
        q, t = corners[(i + 1) % 4], side[(i + 1) % 4]
        if s <= 0:
            out.append(p)
        if (s < 0 < t) or (t < 0 < s):
            f = s / (s - t)
            out.append((p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])))
    return out


class Legend:
    """One legend entry per drawing style that the plot uses."""

    def __init__(self):
        self.handles = {}

    def patch(self, label, style):
        if label not in self.handles:
            keys = ("facecolor", "edgecolor", "linewidth", "linestyle", "hatch", "fill")
            self.handles[label] = Patch(label=label, **{k: v for k, v in style.items() if k in keys})

    def line(self, label, **style):
        if label not in self.handles:
            self.handles[label] = Line2D([], [], label=label, **style)

    def draw(self, ax, **kwargs):
        ax.legend(handles=list(self.handles.values()), fontsize=7, **kwargs)


def draw_footprints(ax, view, legend):
    """Every primitive's full footprint seen from above, lighter when it does not reach the
    flight's heights; a plane (not the floor) where it meets the mean flight height."""
    items = sorted(solids(view.world), key=lambda item: reaches(item[1], item[2], view.band))
    for p, lo, hi in items:
        if (hi[:2] < view.lo[:2]).any() or (lo[:2] > view.hi[:2]).any():
            continue
        key = (p.get("mapped", True), reaches(lo, hi, view.band))
        style = STYLES[key]
        legend.patch(style_label(*key), style)
        z = 2 if key[1] else 1
        if p["type"] in ("sphere", "cylinder"):
            ax.add_patch(Circle(p["centre"][:2], p["radius"], zorder=z, **style))
        else:
            ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], zorder=z, **style))
    for p in planes(view.world):
        n, q = p["normal"], p["point"]
        corners = halfplane((view.lo[0], view.lo[1], view.hi[0], view.hi[1]), n[0], n[1],
                            n[2] * (view.height - q[2]) - n[0] * q[0] - n[1] * q[1])
        if len(corners) >= 3:
            legend.patch("plane (solid side)", PLANE_STYLE)
            ax.add_patch(Polygon(corners, zorder=1, **PLANE_STYLE))


def draw_ground_truth_slice(ax, world, legend):
    """A mesh or OctoMap ground truth: its signed distance on a level grid (world.json), solid
    where it is negative."""
    cut = world.get("ground_truth_slice")
    if not cut:
        return
    x, y, d = slice_grid(cut)
    ax.contourf(x, y, d, levels=[-1e9, 0.0], colors=["0.55"])
    ax.contour(x, y, d, levels=[0.0], colors=["0.25"], linewidths=0.8)
    legend.patch(f"ground truth cut at z = {cut['height']:.1f} m", dict(facecolor="0.55", edgecolor="0.25"))


def slice_grid(cut):
    nx, ny, step = cut["nx"], cut["ny"], cut["step"]
    x = cut["min"][0] + step * np.arange(nx)
    y = cut["min"][1] + step * np.arange(ny)
    return x, y, np.array(cut["distance"], dtype=float).reshape(ny, nx)


def draw_plans(ax, view, legend, u, v, windows):
    """The planned segments (and the local windows) on the axes u, v (0 x, 1 y, 2 z)."""
    for plan in view.plans:
        lo, hi = plan["window"]["min"], plan["window"]["max"]
        if windows:
            ax.add_patch(Rectangle((lo[u], lo[v]), hi[u] - lo[u], hi[v] - lo[v], fill=False, edgecolor="#7fa7d9",
                                   linewidth=0.4, alpha=0.5, zorder=3))
            legend.patch("local windows", dict(fill=False, edgecolor="#7fa7d9", linewidth=0.4))
        if plan["samples"]:
            colour = "#2ca02c" if plan["success"] else "#d62728"
            s = np.array(plan["samples"])
            ax.plot(s[:, 1 + u], s[:, 1 + v], color=colour, linewidth=0.6, alpha=0.6, zorder=4)
            legend.line("planned segments" if plan["success"] else "failed plans", color=colour, linewidth=0.6)


def draw_mission(ax, view, legend, u, v):
    ax.plot(view.path[:, u], view.path[:, v], "k--", linewidth=0.8, zorder=5)
    legend.line("global path", color="k", linestyle="--", linewidth=0.8)
    ax.plot(view.xyz[:, u], view.xyz[:, v], color="#1f77b4", linewidth=2.0, zorder=6)
    ax.plot(view.xyz[:1, u], view.xyz[:1, v], "o", color="#1f77b4", zorder=6)
    legend.line("flown path (dot: start)", color="#1f77b4", linewidth=2.0)
    ax.plot(view.goal[u], view.goal[v], "*", color="#ff7f0e", markersize=14, zorder=7)
    legend.line("goal", color="#ff7f0e", marker="*", markersize=10, linestyle="none")


def title(view, what):
    f = view.flight
    status = "success" if f["success"] else "FAILED"
    return (f"{f['scenario']} seed {f['seed']}: {f['status']} ({status}), {f['plans']} plans, "
            f"min clearance {f['min_clearance_m']:.2f} m\n{what}")


def figure_size(width, height, legend_width):
    """Inches for an equal-aspect plot of width x height metres with a legend beside it."""
    return 8.5 + legend_width, max(3.5, min(9.0, 8.5 * height / max(width, 1e-9) + 1.6))


def top_view(directory, view):
    fig, ax = plt.subplots(figsize=figure_size(*(view.hi - view.lo)[:2], 3.5))
    legend = Legend()
    draw_footprints(ax, view, legend)
    draw_ground_truth_slice(ax, view.world, legend)
    draw_plans(ax, view, legend, 0, 1, windows=True)
    draw_mission(ax, view, legend, 0, 1)
    ax.set_aspect("equal")
    ax.set_xlim(view.lo[0], view.hi[0])
    ax.set_ylim(view.lo[1], view.hi[1])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title(view, f"top view, full footprints; the heights flown: z = {view.band[0]:.2f} .. "
                             f"{view.band[1]:.2f} m"), fontsize=10)
    legend.draw(ax, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.savefig(directory / "top_view.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


def side_view(directory, view):
    """x-z: the obstacles' x-z extents; those beside the flown y range (walls along a corridor)
    as outlines, so they do not hide the flight."""
    xz_lo, xz_hi = view.lo[[0, 2]].copy(), view.hi[[0, 2]].copy()
    near = [(p, lo, hi) for p, lo, hi in solids(view.world) if lo[1] <= view.beside[1] and hi[1] >= view.beside[0]]
    for _, lo, hi in near:  # the obstacles' heights near the path, within 3 m of the flight
        xz_lo[1] = min(xz_lo[1], max(lo[2], view.band[0] - 3.0) - 0.3)
        xz_hi[1] = max(xz_hi[1], min(hi[2], view.band[1] + 3.0) + 0.3)
    width, height = xz_hi - xz_lo
    fig, ax = plt.subplots(figsize=(10, max(3.0, min(8.0, 10 * height / max(width, 1e-9)) + 1.8)))
    legend = Legend()
    beside = f"beside the flight (outside flown y {view.beside[0]:.1f} .. {view.beside[1]:.1f} m)"
    for p, lo, hi in solids(view.world):
        if not any(p is q for q, _, _ in near):
            ax.add_patch(Rectangle((lo[0], lo[2]), hi[0] - lo[0], hi[2] - lo[2], zorder=1, **BESIDE_STYLE))
            legend.patch(f"obstacle {beside}, outline", BESIDE_STYLE)
    for p, lo, hi in sorted(near, key=lambda item: reaches(item[1], item[2], view.band)):
        key = (p.get("mapped", True), reaches(lo, hi, view.band))
        style = STYLES[key]
        legend.patch(style_label(*key), style)
        if p["type"] == "sphere":
            ax.add_patch(Circle((p["centre"][0], p["centre"][2]), p["radius"], zorder=2, **style))
        else:
            ax.add_patch(Rectangle((lo[0], lo[2]), hi[0] - lo[0], hi[2] - lo[2], zorder=2, **style))
    y = float(view.xyz[:, 1].mean()) if len(view.xyz) else float(view.goal[1])
    for p in planes(view.world):
        n, q = p["normal"], p["point"]
        corners = halfplane((xz_lo[0], xz_lo[1], xz_hi[0], xz_hi[1]), n[0], n[2],
                            n[1] * (y - q[1]) - n[0] * q[0] - n[2] * q[2])
        if len(corners) >= 3:
            legend.patch("plane (solid side)", PLANE_STYLE)
            ax.add_patch(Polygon(corners, zorder=1, **PLANE_STYLE))
    cut = view.world.get("ground_truth_slice")
    if cut:  # only the level cut is in the outputs: its solid cells within the flown y range
        x, ys, d = slice_grid(cut)
        rows = (ys >= view.beside[0]) & (ys <= view.beside[1])
        solid = x[(d[rows] < 0).any(axis=0)] if rows.any() else x[:0]
        ax.plot(solid, np.full(len(solid), cut["height"]), "|", color="0.35", markersize=8, zorder=2)
        legend.line(f"ground truth at its cut z = {cut['height']:.1f} m (the outputs hold no other height)",
                    color="0.35", marker="|", markersize=8, linestyle="none")
    draw_plans(ax, view, legend, 0, 2, windows=False)
    draw_mission(ax, view, legend, 0, 2)
    ax.axhspan(view.band[0], view.band[1], color="#1f77b4", alpha=0.06, zorder=0)
    legend.patch("the heights flown", dict(facecolor="#1f77b4", alpha=0.15))
    ax.set_aspect("equal")
    ax.set_xlim(xz_lo[0], xz_hi[0])
    ax.set_ylim(xz_lo[1], xz_hi[1])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(title(view, "side view (x-z): obstacles as their x-z extents"), fontsize=10)
    below = offset_copy(ax.transAxes, fig=fig, y=-32, units="points")  # under the x label
    legend.draw(ax, loc="upper left", bbox_to_anchor=(0.0, 0.0), bbox_transform=below, ncol=2)
    fig.savefig(directory / "side_view.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


def wire_box(lo, hi):
    """The 12 edges of a box."""
    c = [np.array([x, y, z]) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    return [(c[i], c[j]) for i in range(8) for j in range(i + 1, 8) if bin(i ^ j).count("1") == 1]


def wire_cylinder(centre, radius, height, lo_z, hi_z):
    a = np.linspace(0, 2 * math.pi, 25)
    ring = np.stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)], axis=1)
    z0, z1 = max(centre[2] - height / 2, lo_z), min(centre[2] + height / 2, hi_z)
    edges = []
    for z in (z0, z1):
        pts = np.column_stack([ring, np.full(len(ring), z)])
        edges += list(zip(pts[:-1], pts[1:]))
    edges += [((x, y, z0), (x, y, z1)) for x, y in ring[:-1:3]]
    return edges


def wire_sphere(centre, radius):
    edges = []
    a = np.linspace(0, 2 * math.pi, 25)
    for lat in np.linspace(-60, 60, 5) * math.pi / 180:
        pts = np.column_stack([centre[0] + radius * math.cos(lat) * np.cos(a),
                               centre[1] + radius * math.cos(lat) * np.sin(a), np.full(len(a), centre[2] + radius * math.sin(lat))])
        edges += list(zip(pts[:-1], pts[1:]))
    for lon in np.linspace(0, math.pi, 5)[:-1]:
        pts = np.column_stack([centre[0] + radius * np.cos(a) * math.cos(lon),
                               centre[1] + radius * np.cos(a) * math.sin(lon), centre[2] + radius * np.sin(a)])
        edges += list(zip(pts[:-1], pts[1:]))
    return edges


def wire_plane(p, lo, hi):
    """A plane's grid lines within the view box: solved for its dominant normal axis."""
    n, q = np.array(p["normal"], dtype=float), np.array(p["point"], dtype=float)
    k = int(np.argmax(np.abs(n)))
    i, j = [a for a in range(3) if a != k]
    edges = []
    for fixed, free in ((i, j), (j, i)):
        for value in np.linspace(lo[fixed], hi[fixed], 7):
            s = np.linspace(lo[free], hi[free], 2)
            pts = np.zeros((2, 3))
            pts[:, fixed], pts[:, free] = value, s
            pts[:, k] = q[k] - (n[fixed] * (value - q[fixed]) + n[free] * (s - q[free])) / n[k]
            if ((pts[:, k] >= lo[k]) & (pts[:, k] <= hi[k])).all():
                edges.append((pts[0], pts[1]))
    return edges


def view_3d(directory, view):
    lo, hi = view.lo.copy(), view.hi.copy()
    lo[2] = min(lo[2], 0.0) if any(p["normal"][2] > 0.99 for p in planes(view.world)) else lo[2]
    fig = plt.figure(figsize=(10, 7))
    ax = fig.add_subplot(projection="3d")
    legend = Legend()
    colours = {True: "0.4", False: "#c03030"}
    for mapped in (True, False):
        edges = []
        for p, plo, phi in solids(view.world):
            if p.get("mapped", True) != mapped or (phi < lo).any() or (plo > hi).any():
                continue
            if p["type"] == "box":
                edges += wire_box(np.maximum(plo, lo), np.minimum(phi, hi))
            elif p["type"] == "cylinder":
                edges += wire_cylinder(p["centre"], p["radius"], p["height"], lo[2], hi[2])
            else:
                edges += wire_sphere(p["centre"], p["radius"])
        for p in planes(view.world):
            if p.get("mapped", True) == mapped:
                edges += wire_plane(p, lo, hi)
        if edges:
            ax.add_collection3d(Line3DCollection(edges, colors=colours[mapped], linewidths=0.5, alpha=0.6))
            legend.line("obstacle in the prior map" if mapped else "unmapped obstacle (not in the prior map)",
                        color=colours[mapped], linewidth=0.8)
    cut = view.world.get("ground_truth_slice")
    if cut:
        x, y, d = slice_grid(cut)
        cols, rows = (x >= lo[0]) & (x <= hi[0]), (y >= lo[1]) & (y <= hi[1])  # mplot3d does not clip
        if cols.sum() > 1 and rows.sum() > 1:
            ax.contour(x[cols], y[rows], d[np.ix_(rows, cols)], levels=[0.0], zdir="z", offset=cut["height"],
                       colors=["0.3"], linewidths=0.8)
        legend.line(f"ground truth's outline at z = {cut['height']:.1f} m (the outputs hold no other height)",
                    color="0.3", linewidth=0.8)
    ax.plot(view.path[:, 0], view.path[:, 1], view.path[:, 2], "k--", linewidth=0.8)
    legend.line("global path", color="k", linestyle="--", linewidth=0.8)
    if len(view.xyz) > 1:
        top = max(float(np.nanmax(np.where(np.isfinite(view.clearance), view.clearance, np.nan), initial=0.0)),
                  view.radius + 0.5)
        norm = plt.Normalize(view.radius, top)
        segments = np.stack([view.xyz[:-1], view.xyz[1:]], axis=1)
        line = Line3DCollection(segments, cmap="RdYlGn", norm=norm, linewidths=2.5)
        line.set_array(np.minimum(view.clearance[:-1], top))
        ax.add_collection3d(line)
        fig.colorbar(line, ax=ax, shrink=0.6, pad=0.14,
                     label=f"ground-truth clearance (m); red at the robot radius {view.radius:.2f} m")
        ax.plot(*view.xyz[0], "o", color="#1f77b4")
        legend.line("flown path (dot: start), coloured by clearance", color="#2ca02c", linewidth=2.5)
    ax.plot(*view.goal, "*", color="#ff7f0e", markersize=14)
    legend.line("goal", color="#ff7f0e", marker="*", markersize=10, linestyle="none")
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.view_init(elev=30, azim=-65)
    ax.grid(False)  # the axes' grid would read as the floor's wireframe
    ax.set_title(title(view, "3D view, the path coloured by ground-truth clearance"), fontsize=10)
    legend.draw(ax, loc="upper left")
    fig.savefig(directory / "view_3d.png", dpi=120, bbox_inches="tight")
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
    view = Flight(flight, world, plans, rows)
    top_view(directory, view)
    side_view(directory, view)
    view_3d(directory, view)
    clearance(directory, flight, rows)
    loop_time(directory, flight, plans)


if __name__ == "__main__":
    main()
