#!/usr/bin/python3
"""The NLopt table of docs/solvers.md from the Google Benchmark JSON of bench_nlopt_solver
(`scripts/gbench_run.sh BUILD bench_nlopt_solver solvers/nlopt CONDITIONS` writes it):

    scripts/solver_table.py FILE.json

One row per benchmark and evaluation budget: the median over the repetitions of the solve's wall
time, and the run's evaluations, final cost, goal error and the share of the solve spent in the
problem (the counters are the same in every repetition: the solve is deterministic).
"""
import json
import sys

from gbench_table import provenance_line


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    data = json.load(open(sys.argv[1]))
    context = data["context"]
    medians = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
    if not medians:
        sys.exit(f"{sys.argv[1]}: no median aggregates (run with --benchmark_repetitions and "
                 "--benchmark_report_aggregates_only=true)")
    for budget in sorted({int(b["run_name"].rsplit("/", 1)[1]) for b in medians}):
        print(f"| run (budget {budget} evaluations) | µs | evaluations | cost_final | goal error | problem |")
        print("|---|---:|---:|---:|---:|---:|")
        for b in medians:
            kind, algorithm, run_budget = b["run_name"].split("/")
            if int(run_budget) != budget:
                continue
            algorithm = algorithm.replace("_vector_storage_10", ", `vector_storage: 10`")
            goal = b["goal_err_m"]
            goal_text = ("%.0f mm" % (goal * 1e3) if goal >= 0.01 else "%.2g mm" % (goal * 1e3) if goal >= 1e-6
                         else "%.0e m" % goal)
            converged = "" if b["evals"] >= budget else " (converged)"
            print(f"| {kind.replace('_', ' ')}, {algorithm} | {b['real_time']:.0f} | {b['evals']:.0f}{converged} | "
                  f"{b['cost']:.5g} | {goal_text} | {100 * b['problem_share']:.0f} % |")
        print()
    print(provenance_line(data, medians[0], sys.argv[1]))


if __name__ == "__main__":
    main()
