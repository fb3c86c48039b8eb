"""`c3to fly` draws its plots: a short S2 flight on the analytic field writes top_view.png,
side_view.png, view_3d.png, clearance.png and loop_time.png, names them on its "Plots:" line, and
each is a real image (not one colour). Three seconds into S2 the vehicle flies at 1.5 m, below
the unmapped sphere (z 2.1-3.1 m) and above the unmapped low box (z 0-1.2 m): the top view must
still draw both footprints in the light fill of an unmapped obstacle wholly above or below the
flight. Run with /usr/bin/python3, which has Debian's matplotlib (scripts/install-deps.sh); without
it the test fails.
Usage: /usr/bin/python3 flight_plots_test.py C3TO_EXE SOURCE_DIR
"""
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np

PLOTS = ("top_view.png", "side_view.png", "view_3d.png", "clearance.png", "loop_time.png")
LIGHT_UNMAPPED = np.array([0xf8, 0xe0, 0xe0]) / 255.0  # scripts/plot_flight.py STYLES[(False, False)]


def main(c3to, source):
    failures = []
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "flight"
        run = subprocess.run([c3to, "fly", "--pipeline", str(Path(source) / "examples/pipelines/flight_analytic.yaml"),
                              "--scenario", str(Path(source) / "examples/scenarios/s2_corridor_obstacles.yaml"),
                              "--max-time", "3", "--out", str(out)], capture_output=True, text=True, timeout=300)
        if run.returncode not in (0, 1):  # 1: the time limit ends the flight before the goal
            sys.exit(f"c3to fly exited {run.returncode}:\n{run.stdout}\n{run.stderr}")
        plots_line = [line for line in run.stdout.splitlines() if line.startswith("Plots:")]
        if len(plots_line) != 1:
            sys.exit(f"no 'Plots:' line in the output:\n{run.stdout}\n{run.stderr}")
        report = (out / "report.md").read_text()
        for name in PLOTS:
            if name not in report:
                failures.append(f"report.md does not name {name}")
            png = out / name
            if str(png) not in plots_line[0]:
                failures.append(f"the 'Plots:' line does not name {png}: {plots_line[0]}")
            if not png.is_file():
                failures.append(f"{png} was not written")
                continue
            image = mpimg.imread(png)[..., :3]
            height, width = image.shape[:2]
            if height < 200 or width < 300:
                failures.append(f"{name}: {width} x {height} pixels, expected at least 300 x 200")
            colours = np.unique(image.reshape(-1, 3), axis=0)
            if len(colours) < 20:
                failures.append(f"{name}: only {len(colours)} colours, not a drawn plot")
            print(f"{name}: {width} x {height} pixels, {len(colours)} colours")
        top = out / "top_view.png"
        if top.is_file():
            light = (np.abs(mpimg.imread(top)[..., :3] - LIGHT_UNMAPPED) < 1.5 / 255).all(axis=2).sum()
            print(f"top_view.png: {light} pixels of the light unmapped fill")
            if light < 500:
                failures.append(f"top_view.png: {light} pixels of the light unmapped fill, expected the footprints of "
                                "S2's sphere above and low box below the flight (at least 500)")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
