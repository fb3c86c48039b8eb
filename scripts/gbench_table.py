#!/usr/bin/python3
"""A Markdown table from a Google Benchmark JSON file (the project's benchmarks/, run with
--benchmark_repetitions and --benchmark_report_aggregates_only=true), for a generated block of
docs/ (scripts/docs_check.py):

    scripts/gbench_table.py FILE.json [--filter REGEX] [--names OLD=NEW ...] COLUMN ...

Each COLUMN is KEY:HEADER:FORMAT, KEY a field of the benchmark's median aggregate (real_time,
cpu_time, a counter) and FORMAT a printf format ("%.3f"); the first column is the benchmark's
name (--names renames it: `BM_PlanningLoop_S1_Ceres=S1, ceres.yaml`). A line under the table
gives the repetitions, the build (the context's c3to_revision and c3to_build_type, which
scripts/gbench_run.sh records), the CPUs and the date.
"""
import argparse
import json
import re
import sys


def provenance_line(data, median, path):
    """What ran the medians: repetitions, the build (gbench_run.sh's context keys), CPUs, date."""
    c = data["context"]
    return (f"Medians of {median.get('repetitions', '?')} repetitions; build `{c.get('c3to_revision', 'unknown')}` "
            f"({c.get('c3to_build_type', '?')}), {c['num_cpus']} CPUs at {c['mhz_per_cpu']} MHz, {c['date']}"
            f"{', ' + c['c3to_conditions'] if c.get('c3to_conditions') else ''} ({path}).")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("file")
    parser.add_argument("--filter", default=".")
    parser.add_argument("--names", nargs="*", default=[])
    parser.add_argument("columns", nargs="+")
    args = parser.parse_args()
    data = json.load(open(args.file))
    names = dict(n.split("=", 1) for n in args.names)
    columns = [c.split(":", 2) for c in args.columns]
    if any(len(c) != 3 for c in columns):
        sys.exit("a column is KEY:HEADER:FORMAT")
    rows = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median" and re.search(args.filter, b["run_name"])]
    if not rows:
        sys.exit(f"{args.file}: no median aggregate matches '{args.filter}'")
    print("| benchmark | " + " | ".join(c[1] for c in columns) + " |")
    print("|---|" + "---:|" * len(columns))
    for b in rows:
        cells = []
        for key, header, fmt in columns:
            if key not in b:
                sys.exit(f"{args.file}: {b['run_name']} has no '{key}'")
            cells.append(fmt % b[key])
        print(f"| {names.get(b['run_name'], b['run_name'])} | " + " | ".join(cells) + " |")
    print()
    print(provenance_line(data, rows[0], args.file))


if __name__ == "__main__":
    main()
