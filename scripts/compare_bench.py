#!/usr/bin/python3
"""Compares two runs of one bench run by run: whether each run's outcome (status, plans, failed
plans and ground-truth clearance to 1 mm) is the same in B as in A, e.g. before and after a
change that must keep behaviour.

    /usr/bin/python3 scripts/compare_bench.py A B [--all]

A and B are `c3to bench` output folders (or their results.json). Runs are matched by
configuration, scenario and seed. Prints a Markdown table of the runs that differ (--all: of
every run) and a summary line; exits 1 when any outcome differs or a run is missing on one side.
"""
import json
import pathlib
import sys

CLEARANCE_TOLERANCE_M = 1e-3


def read(path):
    p = pathlib.Path(path)
    if p.is_dir():
        p = p / "results.json"
    if not p.is_file():
        sys.exit(f"{p}: not found (give a c3to bench output folder or its results.json)")
    results = json.loads(p.read_text())
    rows = {(r["configuration"], r["scenario"], r["seed"]): r for r in results["rows"]}
    return results["provenance"], rows


def outcome(row):
    m = row["metrics"]
    plans = m.get("plans")
    failed = m.get("plans_failed")
    return (row["status"], None if plans is None else int(plans), None if failed is None else int(failed),
            m.get("gt_min_clearance_m"))


def same(a, b):
    if a[:3] != b[:3]:
        return False
    if a[3] is None or b[3] is None:
        return a[3] is None and b[3] is None
    return abs(a[3] - b[3]) <= CLEARANCE_TOLERANCE_M


def cell(o):
    clearance = "–" if o[3] is None else "%.3f" % o[3]
    return f"{o[0]}, {o[1]} plans ({o[2]} failed), {clearance} m"


def main():
    args = [a for a in sys.argv[1:] if a != "--all"]
    if len(args) != 2:
        sys.exit(__doc__)
    show_all = "--all" in sys.argv[1:]
    (pa, a), (pb, b) = read(args[0]), read(args[1])
    print(f"A: `{pa['git_revision']}` ({pa['date_utc']}), B: `{pb['git_revision']}` ({pb['date_utc']})")
    print()
    print("| configuration | scenario | seed | A | B | same |")
    print("|---|---|---|---|---|---|")
    differ = missing = 0
    for key in sorted(set(a) | set(b), key=lambda k: (k[0], k[1], k[2])):
        if key not in a or key not in b:
            missing += 1
            print(f"| {key[0]} | {key[1]} | {key[2]} | {cell(outcome(a[key])) if key in a else 'not run'} | "
                  f"{cell(outcome(b[key])) if key in b else 'not run'} | no |")
            continue
        oa, ob = outcome(a[key]), outcome(b[key])
        equal = same(oa, ob)
        differ += not equal
        if show_all or not equal:
            print(f"| {key[0]} | {key[1]} | {key[2]} | {cell(oa)} | {cell(ob)} | {'yes' if equal else 'no'} |")
    both = len(set(a) & set(b))
    print()
    print(f"{both - differ} of {both} runs have the same outcome (status, plans, failed plans, ground-truth clearance "
          f"to {CLEARANCE_TOLERANCE_M * 1e3:g} mm); {missing} run(s) only on one side.")
    sys.exit(1 if differ or missing else 0)


if __name__ == "__main__":
    main()
