#!/usr/bin/python3
"""A Markdown table of `c3to fly` outputs: one row per DIR/flight.json given on the command line.
Usage: /usr/bin/python3 scripts/flight_table.py OUT_DIR...
"""
import json
import sys
from pathlib import Path


def main():
    print("| scenario | pipeline | seed | status | collisions | time (s) | plans / failed / brakes | "
          "min / mean clearance (m) | max v (m/s) / a (m/s^2) | loop median / p95 (ms) | wall (s) |")
    print("|---|---|---:|---|---:|---:|---|---|---|---|---:|")
    for directory in sys.argv[1:]:
        j = json.loads((Path(directory) / "flight.json").read_text())
        pipeline = Path(j["pipeline"].strip("<>").replace("embedded ", "")).name
        print(f"| {j['scenario']} | {pipeline} | {j['seed']} | {j['status']} | {j['collisions']} | {j['time_s']:.1f} | "
              f"{j['plans']} / {j['plans_failed']} / {j['brakes']} | {j['min_clearance_m']:.3f} / "
              f"{j['mean_clearance_m']:.3f} | {j['max_velocity']:.2f} / {j['max_acceleration']:.2f} | "
              f"{j['loop_time_ms']['median']:.2f} / {j['loop_time_ms']['p95']:.2f} | {j['wall_time_s']:.1f} |")


if __name__ == "__main__":
    main()
