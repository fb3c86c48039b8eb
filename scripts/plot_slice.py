#!/usr/bin/python3
"""Heat map of one `c3to probe --slice` CSV: signed distance on the plane (diverging colours,
white at 0 m), the zero level set as a black line, unknown space hatched grey and outside space
hatched red, with a legend. Run with /usr/bin/python3 (Debian's python3-matplotlib):
/usr/bin/python3 scripts/plot_slice.py SLICE.csv OUT.png AXIS COLUMNS ROWS
where AXIS (x, y or z) is the fixed axis and COLUMNS x ROWS the grid, first in-plane axis fastest.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.transforms import offset_copy  # noqa: E402


def main(csv_path, png_path, axis, columns, rows):
    with open(csv_path, newline="") as f:
        data = list(csv.DictReader(f))
    if len(data) != columns * rows:
        sys.exit(f"{csv_path}: {len(data)} rows, expected {columns} x {rows}")
    names = [a for a in "xyz" if a != axis]
    u = np.array([float(r[names[0]]) for r in data]).reshape(rows, columns)
    v = np.array([float(r[names[1]]) for r in data]).reshape(rows, columns)
    d = np.array([float(r["distance"]) for r in data]).reshape(rows, columns)
    status = np.array([r["status"] for r in data]).reshape(rows, columns)

    fig, ax = plt.subplots(figsize=(8, 8 * max(0.3, (v.max() - v.min()) / max(1e-9, u.max() - u.min()))))
    extent = (u.min(), u.max(), v.min(), v.max())
    low, high = min(d.min(), -1e-6), max(d.max(), 1e-6)
    image = ax.imshow(d, origin="lower", extent=extent, cmap="RdBu", norm=TwoSlopeNorm(0.0, low, high),
                      interpolation="nearest", aspect="equal")
    fig.colorbar(image, ax=ax, label="signed distance [m]", shrink=0.8)
    legend = []
    if d.min() < 0.0 < d.max():
        ax.contour(u, v, d, levels=[0.0], colors="black", linewidths=1.2)
        legend.append(Line2D([], [], color="black", linewidth=1.2, label="0 m (obstacle surface)"))
    for name, label, colour, hatch in (("unknown", "unknown space", "0.35", "\\\\"),
                                       ("outside", "outside the field", "#c02020", "////")):
        mask = (status == name).astype(float)
        if mask.any():
            # A hatch takes its colour from rcParams when the contour set is made.
            with plt.rc_context({"hatch.color": colour, "hatch.linewidth": 1.2}):
                ax.contourf(u, v, mask, levels=[0.5, 1.5], colors="none", hatches=[hatch])
            ax.contour(u, v, mask, levels=[0.5], colors=colour, linewidths=0.8)
            legend.append(Patch(facecolor="none", edgecolor=colour, hatch=hatch, label=f"{label}, hatched"))
    if legend:
        below = offset_copy(ax.transAxes, fig=fig, y=-32, units="points")  # under the x label
        ax.legend(handles=legend, loc="upper left", bbox_to_anchor=(0.0, 0.0), bbox_transform=below,
                  ncol=len(legend), fontsize=8)
    ax.set_xlabel(f"{names[0]} [m]")
    ax.set_ylabel(f"{names[1]} [m]")
    counts = {s: int((status == s).sum()) for s in ("observed", "unknown", "outside")}
    ax.set_title(f"{axis} = {data[0][axis]} m: black line 0 m; hatched: unknown {counts['unknown']}, "
                 f"outside {counts['outside']} of {len(data)}", fontsize=9)
    fig.savefig(png_path, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
