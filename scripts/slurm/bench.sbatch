#!/usr/bin/env bash
# A c3to bench as a Slurm job array: array task K of N runs the deterministic slice
# `c3to bench BENCH --shard K/N` (runs whose index % N == K - 1) into OUT/shard_K.
#
#   sbatch --array=1-4 --export=ALL,BENCH=examples/bench/paper_table2.yaml,OUT=out/table2 scripts/slurm/bench.sbatch
#   # when every task has ended (or chain it: sbatch --dependency=afterok:JOBID --wrap "..."):
#   c3to bench merge out/table2/shard_* --out out/table2/merged
#
# The merged directory holds the same results.csv/json, summary.md, OMPL logs and plots as one
# unsharded run. Every slice records its host and build; merge refuses slices of different
# revisions. Environment: BENCH and OUT (required), C3TO (the c3to binary, default: on PATH),
# C3TO_BENCH_ARGS (extra options, e.g. --plugin-path DIR goes before `bench`: set C3TO_GLOBAL_ARGS).
#
# Without a cluster, GNU parallel runs the same slices on one machine (-j: parallel slices):
#   parallel -j2 c3to bench BENCH --no-plots --shard {}/4 --out OUT/shard_{} ::: 1 2 3 4
#   c3to bench merge OUT/shard_1 OUT/shard_2 OUT/shard_3 OUT/shard_4 --out OUT/merged
#
#SBATCH --job-name=c3to-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${BENCH:?set BENCH to the bench file}"
: "${OUT:?set OUT to the output directory}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N ...}"
C3TO=${C3TO:-c3to}
# Arrays may start at any index: K counts from the first task.
K=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
N=${SLURM_ARRAY_TASK_COUNT:?Slurm did not set SLURM_ARRAY_TASK_COUNT}
# shellcheck disable=SC2086  # the extra arguments are words on purpose
exec "$C3TO" ${C3TO_GLOBAL_ARGS:-} bench "$BENCH" --no-plots --shard "$K/$N" --out "$OUT/shard_$K" ${C3TO_BENCH_ARGS:-}
