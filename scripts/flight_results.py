#!/usr/bin/python3
"""Writes docs/flight_results.md from the results.json of `c3to bench` fly-mode runs.

    scripts/flight_results.py INPUT [INPUT ...] > docs/flight_results.md
    scripts/flight_results.py --digest OUT_DIR > docs/data/flight_results/NAME.json

Each INPUT is one `c3to bench --out` folder or a digest of one (a .json file written by
--digest: the results.json without the scenarios' worlds and the flown trajectories, which the
tables do not use; docs/data/flight_results/ holds the digests docs/flight_results.md is made
from, and scripts/docs_check.py checks that it is current). Inputs of the same bench (slices run
with --run or --shard) are pooled into one section, and each slice's provenance (revision, date,
command, the fields it flew) is listed, so that slices of different builds are never passed off
as one run. A run (matrix index) in two inputs is taken from the later one on the command line,
and the slice table counts for each input only the runs taken from it: rerun a pipeline's runs
after a change and give the new input last.
Every figure in the output is computed here from the rows; nothing is typed by hand.
"""
import collections
import json
import re
import statistics
import sys


def read_results(path):
    with open(path if path.endswith(".json") else f"{path}/results.json") as f:
        return json.load(f)


def digest(r):
    """The parts of a results.json the tables read."""
    bench = {k: r["bench"][k] for k in ("name", "description", "run_count", "source", "mode", "max_velocity",
                                         "max_acceleration", "seeds")}
    bench["configurations"] = [{"label": c["label"]} for c in r["bench"]["configurations"]]
    rows = [{k: row[k] for k in ("index", "configuration", "scenario", "seed", "status", "success", "message",
                                 "loop_times_ms", "metrics")} for row in r["rows"]]
    # The machine's own names (its host name, output folder, checkout) say nothing of the run.
    provenance = {k: v for k, v in r["provenance"].items() if k != "hostname"}
    command = re.sub(r"--out \S+", "--out DIR", provenance["command"])
    provenance["command"] = re.sub(r"\S*/(examples/\S+)", r"\1", command)
    return {"format": "c3to-flight-results-digest/1", "bench": bench, "provenance": provenance, "rows": rows}


def grown_bench(a, b):
    """The larger of two versions of a bench file when one only appends pipelines to the other (its
    configurations begin with the other's and both cover the same scenarios and seeds, so the
    runs they share keep their indices), else None."""
    small, large = sorted((a, b), key=lambda x: len(x["configurations"]))
    labels = [c["label"] for c in small["configurations"]]
    if [c["label"] for c in large["configurations"]][:len(labels)] != labels or not labels:
        return None
    per_configuration = small["run_count"] // len(labels)
    if per_configuration * len(labels) != small["run_count"] or \
            per_configuration * len(large["configurations"]) != large["run_count"]:
        return None
    return large


def load(dirs):
    benches = collections.OrderedDict()
    for d in dirs:
        r = read_results(d)
        name = r["bench"]["name"]
        b = benches.setdefault(name, {"bench": r["bench"], "slices": [], "rows": {}, "taken_from": {}})
        if b["bench"]["run_count"] != r["bench"]["run_count"]:
            grown = grown_bench(b["bench"], r["bench"])
            if grown is None:
                sys.exit(f"{d}: bench '{name}' has {r['bench']['run_count']} runs here and {b['bench']['run_count']} "
                         "in an earlier folder: not the same bench file (nor one with pipelines appended)")
            b["bench"] = grown
        b["slices"].append({"provenance": r["provenance"]})
        for row in r["rows"]:
            earlier = b["rows"].get(row["index"])
            if earlier and (earlier["configuration"], earlier["scenario"], earlier["seed"]) != \
                    (row["configuration"], row["scenario"], row["seed"]):
                sys.exit(f"{d}: run {row['index']} of bench '{name}' is {row['configuration']} / {row['scenario']} / "
                         f"seed {row['seed']} here and {earlier['configuration']} / {earlier['scenario']} / seed "
                         f"{earlier['seed']} in an earlier folder: not the same bench file")
            b["rows"][row["index"]] = row
            b["taken_from"][row["index"]] = len(b["slices"]) - 1
    for b in benches.values():
        for k, sl in enumerate(b["slices"]):
            taken = [b["rows"][i] for i, s in b["taken_from"].items() if s == k]
            sl["runs"] = len(taken)
            sl["configurations"] = sorted({row["configuration"] for row in taken})
        b["slices"] = [sl for sl in b["slices"] if sl["runs"] > 0]
    return benches


def family(scenario):
    """The table a run is pooled into: a generated scenario's seeds ("indoor seed=3") and numbered
    scenarios of one kind ("atlas doors 03") share one."""
    return re.sub(r" (seed=)?\d+$", "", scenario)


def fmt(v, spec="%.3f"):
    return "–" if v is None else spec % v


def command_text(command):
    # The output folder is the machine's own; the rest says how the run was made.
    command = re.sub(r"--out \S+", "--out DIR", command)
    return re.sub(r"(--run \d+ ){4,}(--run \d+)?", lambda m: f"--run ... ({m.group(0).count('--run')} runs) ", command).strip()


def provenance_table(b):
    lines = ["| slice | runs | fields | revision (the binary's own) | CPU | build | started (UTC) | command |",
             "|---|---|---|---|---|---|---|---|"]
    for k, sl in enumerate(b["slices"], 1):
        p = sl["provenance"]
        lines.append(f"| {k} | {sl['runs']} | {', '.join(sl['configurations'])} | `{p['git_revision']}` (c3to {p['version']}) | "
                     f"{p['cpu_model']} ({p['cpu_isa']}) | {p['build_type']}, {p['compiler']}, `{p['cxx_flags'].strip()}` | "
                     f"{p['date_utc']} | `{command_text(p['command'])}` |")
    revisions = {sl["provenance"]["git_revision"] for sl in b["slices"]}
    note = "" if len(revisions) == 1 else (
        f"\n\nThe slices come from {len(revisions)} builds: each row of the tables below names its field, and "
        "the slice table says which build flew it.")
    return "\n".join(lines) + f"\n\n{len(b['rows'])} of the bench's {b['bench']['run_count']} runs." + note


def metric(row, name):
    return row["metrics"].get(name)


def family_table(rows, configurations):
    lines = ["| field (pipeline) | runs | reached goal | collisions | ground-truth clearance min / mean m | "
             "flight time median s | plans (failed) per flight, median | loop median / p95 ms | statuses |",
             "|---|---|---|---|---|---|---|---|---|"]
    for config in configurations:
        cell = [r for r in rows if r["configuration"] == config]
        if not cell:
            continue
        reached = sum(r["status"] == "reached_goal" for r in cell)
        collided = sum((metric(r, "collisions") or 0) > 0 for r in cell)
        clear = [metric(r, "gt_min_clearance_m") for r in cell if metric(r, "gt_min_clearance_m") is not None]
        means = [metric(r, "gt_mean_clearance_m") for r in cell if metric(r, "gt_mean_clearance_m") is not None]
        times = [metric(r, "flight_time_s") for r in cell if r["status"] == "reached_goal"]
        plans = [metric(r, "plans") for r in cell]
        failed = [metric(r, "plans_failed") for r in cell]
        loops = sorted(t for r in cell for t in r["loop_times_ms"])
        p95 = loops[max(0, -(-95 * len(loops) // 100) - 1)] if loops else None
        statuses = collections.Counter(r["status"] for r in cell)
        lines.append(
            f"| {config} | {len(cell)} | {reached} ({100.0 * reached / len(cell):.0f}%) | {collided} | "
            f"{fmt(min(clear) if clear else None)} / {fmt(statistics.mean(means) if means else None)} | "
            f"{fmt(statistics.median(times) if times else None, '%.1f')} | "
            f"{statistics.median(plans):.0f} ({statistics.median(failed):.0f}) | "
            f"{fmt(statistics.median(loops) if loops else None, '%.2f')} / {fmt(p95, '%.2f')} | "
            f"{', '.join(f'{s} {n}' for s, n in statuses.most_common())} |")
    return "\n".join(lines)


def bench_section(b):
    bench = b["bench"]
    rows = [b["rows"][i] for i in sorted(b["rows"])]
    configurations = [c["label"] for c in bench["configurations"]]
    out = [f"## {bench['name']}: {bench['description']}", "",
           f"Bench file `{bench['source']}` ({bench['mode']} mode; dynamic limits {bench['max_velocity']:g} m/s, "
           f"{bench['max_acceleration']:g} m/s²; noise seeds {', '.join(str(s) for s in bench['seeds'])}).", "",
           provenance_table(b), ""]
    families = list(collections.OrderedDict.fromkeys(family(r["scenario"]) for r in rows))
    for fam in families:
        members = [r for r in rows if family(r["scenario"]) == fam]
        scenarios = sorted({r["scenario"] for r in members})
        out += [f"### {fam} ({len(scenarios)} scenario{'s' if len(scenarios) > 1 else ''} × "
                f"{len({r['seed'] for r in members})} noise seed{'s' if len({r['seed'] for r in members}) > 1 else ''})",
                "", family_table(members, configurations), ""]
    failed = [r for r in rows if r["status"] != "reached_goal"]
    if failed:
        out += ["Flights that did not reach the goal (rerun one: `c3to bench " + bench["source"] +
                " --out DIR --run INDEX`):", "",
                "| index | field | scenario | noise seed | status | message |", "|---|---|---|---|---|---|"]
        for r in failed:
            message = r["message"].replace("|", "\\|").replace("\n", " ")
            out.append(f"| {r['index']} | {r['configuration']} | {r['scenario']} | {r['seed']} | {r['status']} | {message} |")
        out.append("")
    return "\n".join(out)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if sys.argv[1] == "--digest":
        if len(sys.argv) != 3:
            sys.exit(__doc__)
        json.dump(digest(read_results(sys.argv[2])), sys.stdout, indent=0, sort_keys=True)
        print()
        return
    benches = load(sys.argv[1:])
    print("<!-- generated: /usr/bin/python3 scripts/flight_results.py " + " ".join(sys.argv[1:]) +
          " (scripts/docs_check.py checks it; edit the inputs, not this file) -->")
    print("# Closed-loop flight results\n")
    print("Generated by `scripts/flight_results.py` from digests of the `results.json` of the `c3to bench` runs "
          "named in each section's provenance (docs/data/flight_results/); not edited by hand. Regenerate with "
          "`scripts/flight_results.sh` (it runs the benches, writes the digests and runs this script).\n")
    print("What the columns mean: *reached goal* is the flight's own status, checked against the ground truth "
          "(a flight that came closer to the ground truth's solids than the scenario's robot radius ends "
          "`collision`); *collisions* counts flights with any such sample; *ground-truth clearance* is the exact "
          "distance from the flown path to the world's solids (min over flights, mean of the flights' means); "
          "*flight time* is simulated time to the goal over the flights that reached it; *loop* is the planner's "
          "wall clock per plan, pooled over every plan of the cell, on a shared 2-core machine that ran two "
          "flights at a time (timings are indicative, outcomes are not).\n")
    for b in benches.values():
        print(bench_section(b))


if __name__ == "__main__":
    main()
