#!/usr/bin/env bash
# A golden-image suite as a Slurm job array: task i runs shard i - SLURM_ARRAY_TASK_MIN + 1 of
# SLURM_ARRAY_TASK_COUNT (glint reads both), writing results/shard-<i>. Then one merge job:
#   jobid=$(sbatch --parsable docs/ci/slurm-array.sh)
#   sbatch --dependency=afterany:"$jobid" --wrap 'build/glint check --merge results/shard-* --out results/report'
# The merge's exit code is the suite's verdict (docs/diff.md). A task exits 0 for any comparison
# outcome (kept in exit_code beside its report) and fails only on errors (64 and up).
# GLINT (default build/glint) and GLINT_RESULTS (default results) may be overridden.
# Checked by tests/ci_recipes_check.py (bash -n, shellcheck, and 4 tasks run for real).
#SBATCH --job-name=glint-golden
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --output=glint-golden-%A_%a.log
set -uo pipefail
cd "${SLURM_SUBMIT_DIR:-.}" || exit 70
glint=${GLINT:-build/glint}
out="${GLINT_RESULTS:-results}/shard-${SLURM_ARRAY_TASK_ID:?not a Slurm array task}"
"$glint" check tests/lecture_suite.json --shard env --out "$out"
code=$?
mkdir -p "$out" && echo "$code" > "$out/exit_code"
[ "$code" -lt 64 ] || exit "$code"
