#!/usr/bin/python3
"""scripts/compare_bench.py: two runs of a bench with the same outcomes compare equal (exit 0);
a changed status, plan count or clearance beyond 1 mm, or a run on one side only, is named in the
table and exits 1; a clearance within 1 mm is the same outcome.

    compare_bench_test.py SOURCE_DIR
"""
import copy
import json
import pathlib
import subprocess
import sys
import tempfile


def results(rows):
    return {"provenance": {"git_revision": "0123456789ab", "date_utc": "2026-12-25T00:00:00Z"},
            "rows": [{"configuration": c, "scenario": s, "seed": 1, "status": st,
                      "metrics": {"plans": p, "plans_failed": 0, "gt_min_clearance_m": g}} for c, s, st, p, g in rows]}


def compare(script, a, b, folder):
    for name, r in (("a", a), ("b", b)):
        (folder / name).mkdir(exist_ok=True)
        (folder / name / "results.json").write_text(json.dumps(r))
    run = subprocess.run([sys.executable, script, str(folder / "a"), str(folder / "b")], capture_output=True, text=True)
    return run.returncode, run.stdout


def main():
    script = str(pathlib.Path(sys.argv[1]) / "scripts" / "compare_bench.py")
    base = results([("voxel", "S1", "reached_goal", 24, 0.5), ("octomap", "S1", "reached_goal", 25, 0.4)])
    failures = []
    with tempfile.TemporaryDirectory() as d:
        folder = pathlib.Path(d)
        code, out = compare(script, base, base, folder)
        if code != 0 or "2 of 2 runs have the same outcome" not in out:
            failures.append("identical runs: " + out)
        near = copy.deepcopy(base)
        near["rows"][0]["metrics"]["gt_min_clearance_m"] = 0.5004
        code, out = compare(script, base, near, folder)
        if code != 0:
            failures.append("0.4 mm apart is the same outcome: " + out)
        for what, change in (("status", ("status", "collision")), ("plans", ("plans", 30)),
                             ("clearance", ("gt_min_clearance_m", 0.49))):
            other = copy.deepcopy(base)
            key, value = change
            if key == "status":
                other["rows"][1]["status"] = value
            else:
                other["rows"][1]["metrics"][key] = value
            code, out = compare(script, base, other, folder)
            if code != 1 or "| octomap | S1 | 1 |" not in out or "1 of 2 runs" not in out:
                failures.append(f"a changed {what} is not named: exit {code}\n{out}")
        fewer = copy.deepcopy(base)
        fewer["rows"].pop()
        code, out = compare(script, base, fewer, folder)
        if code != 1 or "not run" not in out:
            failures.append(f"a run on one side only is not named: exit {code}\n{out}")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
