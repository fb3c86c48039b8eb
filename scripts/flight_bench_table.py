#!/usr/bin/env python3
"""Summarises `c3to bench` fly-mode results (results.json) as the Markdown table of
docs/flight_results.md: one row per configuration and scenario family (generated scenarios'
"label seed=N" pooled), with the bench's provenance.

    /usr/bin/python3 scripts/flight_bench_table.py out/flights_corridors/results.json ...
"""
import collections
import json
import statistics
import sys


def family(scenario):
    return scenario.split(" seed=")[0]


def main(paths):
    for path in paths:
        with open(path) as f:
            bench = json.load(f)
        p = bench["provenance"]
        print(f"`{p['command']}` — revision `{p['git_revision']}`, {p['cpu_model']} ({p['cpu_isa']}), "
              f"{p['build_type']} {p['compiler']}, {p['date_utc']}")
        print()
        groups = collections.OrderedDict()
        for row in bench["rows"]:
            groups.setdefault((row["configuration"], family(row["scenario"])), []).append(row)
        print("| configuration | scenario | runs | reached goal | collisions | dynamic-limit violations | "
              "min / median ground-truth clearance (m) | max a (m/s²) | median flight time (s) | failures |")
        print("|---|---|---:|---:|---:|---:|---|---:|---:|---|")
        for (configuration, scenario), rows in groups.items():
            m = [r["metrics"] for r in rows]
            ok = sum(1 for r in rows if r["success"])
            collided = sum(1 for x in m if (x.get("collisions") or 0) > 0)
            violated = sum(1 for x in m if (x.get("dynamic_violations") or 0) > 0)
            clearances = [x["gt_min_clearance_m"] for x in m if x.get("gt_min_clearance_m") is not None]
            accelerations = [x["max_acceleration"] for x in m if x.get("max_acceleration") is not None]
            times = [x["flight_time_s"] for x in m if x.get("flight_time_s") is not None]
            failures = collections.Counter(r["status"] for r in rows if not r["success"])
            print(f"| {configuration} | {scenario} | {len(rows)} | {ok}/{len(rows)} | {collided} | {violated} | "
                  f"{min(clearances):.3f} / {statistics.median(clearances):.3f} | {max(accelerations):.2f} | "
                  f"{statistics.median(times):.1f} | "
                  f"{', '.join(f'{k} x{v}' for k, v in failures.items()) or '–'} |")
        print()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
