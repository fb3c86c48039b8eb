#!/usr/bin/python3
"""Writes a Markdown table of `c3to bench` accuracy-mode runs: each configuration's error on the
ray-swept mask (the points a mapping ray passed: the same for every field of a scenario) per
scenario family, beside a reference configuration's.

    scripts/accuracy_table.py INPUT --reference LABEL
    scripts/accuracy_table.py --digest OUT_DIR > docs/data/accuracy/NAME.json

INPUT is a `c3to bench --out` folder or a digest of one (--digest: the results.json without the
scenarios' worlds, the bench text and the trajectories, which the table does not use). A
generated scenario's seeds ("indoor seed=3") are one family: its cells are means over the seeds.
Each cell: MAE in mm and, in parentheses, the ratio to the reference configuration's MAE on the
same scenarios. Every figure is computed here from the rows; nothing is typed by hand.
"""
import argparse
import collections
import json
import re
import statistics
import sys


def read_results(path):
    with open(path if path.endswith(".json") else f"{path}/results.json") as f:
        return json.load(f)


def digest(r):
    bench = {k: r["bench"][k] for k in ("name", "description", "run_count", "source", "mode", "accuracy", "seeds")}
    bench["configurations"] = [{"label": c["label"]} for c in r["bench"]["configurations"]]
    rows = [{k: row[k] for k in ("index", "configuration", "scenario", "seed", "status", "success", "message", "metrics",
                                 "field")} for row in r["rows"]]
    provenance = {k: v for k, v in r["provenance"].items() if k != "hostname"}
    command = re.sub(r"--out \S+", "--out DIR", provenance["command"])
    provenance["command"] = re.sub(r"\S*/(examples/\S+)", r"\1", command)
    return {"format": "c3to-accuracy-digest/1", "bench": bench, "provenance": provenance, "rows": rows}


def family(scenario):
    return re.sub(r" seed=\d+$", "", scenario)


def blas(rows):
    """The BLAS core a trained field names in its description (the fused trainer's products)."""
    for row in rows:
        m = re.search(r"on (OpenBLAS \S+).*?\(core (\w+)\)", row.get("field") or "")
        if m:
            return f"{m.group(1)}, core {m.group(2)}"
    return None


def table(r, reference):
    rows = [row for row in r["rows"] if row["status"] == "ok"]
    families = list(collections.OrderedDict((family(row["scenario"]), None) for row in rows))
    configurations = [c["label"] for c in r["bench"]["configurations"]]
    if reference not in configurations:
        sys.exit(f"--reference '{reference}' is not a configuration of bench '{r['bench']['name']}': {configurations}")

    def cell(configuration, fam, key):
        values = [row["metrics"].get(key) for row in rows if row["configuration"] == configuration and
                  family(row["scenario"]) == fam and row["metrics"].get(key) is not None]
        return statistics.mean(values) if values else None

    header = "| configuration | " + " | ".join(f"{f}: MAE mm (× {reference.split(' (')[0]})" for f in families) + \
             " | bias mm, " + " / ".join(families) + " | map update s, " + " / ".join(families) + " |"
    lines = [header, "|---|" + "---|" * (len(families) + 2)]
    for c in configurations:
        cells = []
        for f in families:
            mae, ref = cell(c, f, "accuracy_swept_mae_m"), cell(reference, f, "accuracy_swept_mae_m")
            cells.append("–" if mae is None else f"{1e3 * mae:.1f}" + (f" ({mae / ref:.2f})" if ref else ""))
        bias = [cell(c, f, "accuracy_swept_bias_m") for f in families]
        update = [cell(c, f, "map_update_ms") for f in families]
        lines.append(f"| {c} | " + " | ".join(cells) + " | " +
                     " / ".join("–" if b is None else f"{1e3 * b:+.1f}" for b in bias) + " | " +
                     " / ".join("–" if u is None else f"{u / 1e3:.1f}" for u in update) + " |")
    p = r["provenance"]
    seeds = collections.Counter(family(row["scenario"]) for row in rows if row["configuration"] == reference)
    pooled = ", ".join(f"{f} over {n} seeds" for f, n in seeds.items() if n > 1)
    core = blas(r["rows"])
    lines.append("")
    lines.append(f"Bench `{r['bench']['name']}`, {len(rows)} of {r['bench']['run_count']} runs ok"
                 + (f" ({pooled}: means)" if pooled else "") + f"; build `{p['git_revision']}` ({p['build_type']}, "
                 f"{p['compiler']}) on {p['cpu_model']} ({p['cpu_isa']})" + (f", trainer BLAS {core}" if core else "") +
                 f", {p['date_utc']}, `{p['command']}`. Mask: the points a mapping ray swept with a true distance in "
                 f"[0, {r['bench']['accuracy']['range']:g}) m; map update: integration and training, wall clock.")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("input", nargs="?")
    parser.add_argument("--reference", help="configuration label the ratios divide by")
    parser.add_argument("--digest", metavar="OUT_DIR", help="print the digest of a bench output folder")
    args = parser.parse_args()
    if args.digest:
        json.dump(digest(read_results(args.digest)), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return
    if not args.input or not args.reference:
        parser.error("give INPUT and --reference, or --digest OUT_DIR")
    print(table(read_results(args.input), args.reference))


if __name__ == "__main__":
    main()
