#!/usr/bin/python3
"""The table of docs/ros.md "What an update costs the planner", from the JSON files that
`field_changes_bench --json` writes (scripts/field_changes.sh runs the cases):

    scripts/field_changes_table.py DIR    (its *.json, in name order)
"""
import json
import pathlib
import sys


def ms(v):
    return "%.0f" % v if v >= 100 else "%.1f" % v


def size(b):
    return "%.0f kB" % (b / 1e3) if b < 1e6 else "%.1f MB" % (b / 1e6)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: field_changes_table.py DIR (the JSON files of field_changes_bench --json)")
    runs = [json.loads(f.read_text()) for f in sorted(pathlib.Path(sys.argv[1]).glob("*.json"))]
    if not runs:
        sys.exit(f"{sys.argv[1]}: no JSON files of field_changes_bench --json")
    builds = sorted({(r["provenance"]["git_revision"], r["provenance"]["build_type"], r["provenance"]["cpu_model"],
                      r["provenance"]["cpu_isa"]) for r in runs})
    dates = sorted(r["provenance"]["date_utc"] for r in runs)
    print("| field, map | updates | apply changes: median / p95 | bytes per update (median) | full export: bytes, apply "
          "| the whole file (`~field: snapshots`): bytes, load |")
    print("|---|---|---|---|---|---|")
    for r in runs:
        name = {"voxel_esdf_field": "voxel", "octomap_field": "OctoMap", "siren_field": "SIREN"}.get(r["field"], r["field"])
        where = r["map"] + (" (from its prior map)" if r["prior"] else "")
        a, f, w = r["apply_ms"], r["full_export"], r["whole_file"]
        print(f"| {name}, {where} | {r['updates']} | {ms(a['median'])} / {ms(a['p95'])} ms | {size(r['bytes_median'])} | "
              f"{size(f['bytes'])}, {ms(f['apply_ms'])} ms | {size(w['bytes'])}, {ms(w['load_ms'])} ms |")
    print()
    for revision, build, cpu, isa in builds:
        print(f"Build `{revision}` ({build}) on {cpu} ({isa}), one run per row, {dates[0]} to {dates[-1]}; "
              "the commands are in each row's file under docs/data/field_changes/.")


if __name__ == "__main__":
    main()
