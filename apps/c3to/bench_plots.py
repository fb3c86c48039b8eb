# Plots of a c3to bench, drawn from DIR/results.json. `c3to bench` writes this script into its
# output directory and runs it with /usr/bin/python3 (Debian's matplotlib); rerun it by hand as
#   /usr/bin/python3 DIR/plots.py DIR
# Writes DIR/plots/: loop_time.png (box plot per configuration), clearance_vs_length.png,
# success_rate.png and topview_<scenario>.png (every configuration's trajectory on the world);
# for an accuracy bench (nothing planned) accuracy.png instead, the field errors per configuration.
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def stem(label):
    return "".join(c if c.isalnum() or c in "-." else "_" for c in label) or "unnamed"


def finite(v):
    return v is not None and math.isfinite(v)


def accuracy_plot(bench, rows, out, footer):
    """MAE, RMSE and p95 |error| of every configuration on every scenario: on each field's own
    observed points (the default mask) and on the points a mapping ray swept (the same for all)."""
    cells = [(c["label"], s["label"]) for s in bench["scenarios"] for c in bench["configurations"]]
    masks = [("accuracy_", "each field's observed points, 0 <= d < range"),
             ("accuracy_swept_", "the same points for every field: swept by a mapping ray")]
    fig, axes = plt.subplots(1, len(masks), figsize=(13, max(3.0, 0.45 * len(cells) + 1.5)), sharey=True)
    for ax, (prefix, title) in zip(axes, masks):
        for k, (name, colour) in enumerate([("mae", "tab:blue"), ("rmse", "tab:orange"), ("p95", "tab:red")]):
            values = []
            for c, s in cells:
                key = "%s%s_m" % (prefix, name)
                measured = [r["metrics"].get(key) for r in rows
                            if r["configuration"] == c and r["scenario"] == s and finite(r["metrics"].get(key))]
                values.append(1e3 * sum(measured) / len(measured) if measured else 0.0)
            ax.barh([i + 0.27 * (k - 1) for i in range(len(cells))], values, height=0.27, color=colour,
                    label=name.upper() if name != "p95" else "p95 |error|")
        ax.set_xlabel("|field - exact distance| (mm)")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="best")
    axes[0].set_yticks(range(len(cells)))
    axes[0].set_yticklabels(["%s | %s" % cell if len(bench["scenarios"]) > 1 else cell[0] for cell in cells])
    axes[0].invert_yaxis()
    fig.suptitle("Field accuracy against the ground truth")
    fig.text(0.01, 0.005, footer, fontsize=6)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(os.path.join(out, "accuracy.png"), dpi=110)
    plt.close(fig)


def main(directory):
    with open(os.path.join(directory, "results.json")) as f:
        results = json.load(f)
    bench, rows = results["bench"], results["rows"]
    out = os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    configs = [c["label"] for c in bench["configurations"]]
    scenarios = [s["label"] for s in bench["scenarios"]]
    prov = results["provenance"]
    footer = "%s | %s | %s" % (bench["name"], prov["git_revision"], prov["cpu_model"])
    height = max(3.0, 0.32 * len(configs) + 1.5)
    if bench["mode"] == "accuracy":
        accuracy_plot(bench, rows, out, footer)
        return

    # Loop time per configuration (all timed plans of every scenario and seed).
    fig, ax = plt.subplots(figsize=(9, height))
    data = [[t for r in rows if r["configuration"] == c for t in r["loop_times_ms"]] for c in configs]
    shown = [(c, d) for c, d in zip(configs, data) if d]
    if shown:
        ax.boxplot([d for _, d in shown], vert=False, labels=[c for c, _ in shown], showfliers=True)
        ax.set_xscale("log")
    ax.set_xlabel("loop time per plan (ms, log scale)")
    ax.set_title("Loop time per configuration")
    fig.text(0.01, 0.005, footer, fontsize=6)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(os.path.join(out, "loop_time.png"), dpi=110)
    plt.close(fig)

    # Ground-truth minimum clearance against path length, one point per run.
    fig, ax = plt.subplots(figsize=(8, 5.5))
    markers = "osD^v<>pX*h"
    for i, c in enumerate(configs):
        for j, s in enumerate(scenarios):
            pts = [(r["metrics"]["path_length_m"], r["metrics"]["gt_min_clearance_m"]) for r in rows
                   if r["configuration"] == c and r["scenario"] == s and finite(r["metrics"]["path_length_m"])]
            if pts:
                ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker=markers[j % len(markers)],
                           color=plt.cm.tab20(i % 20), label="%s | %s" % (c, s) if len(scenarios) > 1 else c)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("path length (m)")
    ax.set_ylabel("minimum clearance, ground truth (m)")
    ax.set_title("Clearance vs length")
    if configs:
        ax.legend(fontsize=6, loc="best")
    fig.text(0.01, 0.005, footer, fontsize=6)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(os.path.join(out, "clearance_vs_length.png"), dpi=110)
    plt.close(fig)

    # Success rate per configuration.
    fig, ax = plt.subplots(figsize=(9, height))
    rates = []
    for c in configs:
        rs = [r for r in rows if r["configuration"] == c]
        rates.append(sum(1 for r in rs if r["success"]) / len(rs) if rs else 0.0)
    ax.barh(range(len(configs)), rates, color="tab:green")
    ax.set_yticks(range(len(configs)))
    ax.set_yticklabels(configs)
    ax.set_xlim(0, 1)
    ax.set_xlabel("success rate")
    ax.set_title("Success rate per configuration")
    fig.text(0.01, 0.005, footer, fontsize=6)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(os.path.join(out, "success_rate.png"), dpi=110)
    plt.close(fig)

    # Top view per scenario: the world's footprints, the global path, every trajectory.
    for scenario in bench["scenarios"]:
        fig, ax = plt.subplots(figsize=(9, 6))
        xs = [p[0] for p in scenario["global_path"]] + [scenario["start"][0]]
        ys = [p[1] for p in scenario["global_path"]] + [scenario["start"][1]]
        for i, c in enumerate(configs):
            for r in rows:
                if r["configuration"] == c and r["scenario"] == scenario["label"] and r["trajectory"]:
                    tx = [p[0] for p in r["trajectory"]]
                    ty = [p[1] for p in r["trajectory"]]
                    xs += tx
                    ys += ty
                    ax.plot(tx, ty, color=plt.cm.tab20(i % 20), lw=1.2,
                            label=c if r["seed"] == bench["seeds"][0] else None)
        for p in scenario["world"]:
            cx, cy = p["centre"][0], p["centre"][1]
            if p["type"] == "box":
                ax.add_patch(patches.Rectangle((cx - p["size"][0] / 2, cy - p["size"][1] / 2), p["size"][0],
                                               p["size"][1], color="0.6", alpha=0.7))
            elif p["type"] in ("cylinder", "sphere"):
                ax.add_patch(patches.Circle((cx, cy), p["radius"], color="0.4", alpha=0.7))
        ax.plot([p[0] for p in scenario["global_path"]], [p[1] for p in scenario["global_path"]], "k--", lw=0.8,
                label="global path")
        ax.plot([scenario["start"][0]], [scenario["start"][1]], "k^", label="start")
        margin = 1.0
        ax.set_xlim(min(xs) - margin, max(xs) + margin)
        ax.set_ylim(min(ys) - margin - 1.5, max(ys) + margin + 1.5)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title("%s: top view" % scenario["label"])
        ax.legend(fontsize=6, loc="upper right")
        fig.text(0.01, 0.005, footer, fontsize=6)
        fig.tight_layout(rect=(0, 0.02, 1, 1))
        fig.savefig(os.path.join(out, "topview_%s.png" % stem(scenario["label"])), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plots.py BENCH_OUTPUT_DIR")
    main(sys.argv[1])
