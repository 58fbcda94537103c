#!/usr/bin/env bash
# A study (or any eulerlab command that takes --shard) as a Slurm job array, then one job
# that merges the shards (README, "Threads and shards of a sweep").
#
#   tools/slurm-study.sh submit N OUT eulerlab study stability --seed 3
#       submits an array of N tasks, task K running
#           eulerlab study stability --seed 3 --shard K/N --out OUT/shard-K --threads CPUS
#       and a job, after all of them succeed, running
#           eulerlab merge OUT/shard-1 ... OUT/shard-N --out OUT/merged
#       SBATCH options for both go in $SBATCH_OPTIONS (e.g. "--partition=short --time=1:00:00").
#
#   tools/slurm-study.sh shard OUT eulerlab study stability ...
#       what each array task runs (K and N from SLURM_ARRAY_TASK_ID and
#       SLURM_ARRAY_TASK_COUNT, CPUS from SLURM_CPUS_PER_TASK, default 1).
#
# DRY_RUN=1 prints the sbatch commands instead of submitting them.
set -eu

usage() {
    sed -n '2,17p' "$0" >&2
    exit 2
}

[ $# -ge 1 ] || usage
mode=$1
shift
case "$mode" in
submit)
    [ $# -ge 3 ] || usage
    n=$1 out=$2
    shift 2
    case "$n" in '' | *[!0-9]* | 0) echo "slurm-study.sh: N must be a whole number >= 1, not '$n'" >&2; exit 2 ;; esac
    self=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")
    quoted=$(printf ' %q' "$@")
    shards=$(for k in $(seq 1 "$n"); do printf ' %q' "$out/shard-$k"; done)
    # shellcheck disable=SC2086
    array=(sbatch --parsable ${SBATCH_OPTIONS:-} --job-name=eulerlab-shards --array=1-"$n" --cpus-per-task="${CPUS:-2}"
           --wrap="$(printf '%q' "$self") shard $(printf '%q' "$out")$quoted")
    if [ "${DRY_RUN:-0}" = 1 ]; then
        printf '%q ' "${array[@]}"; echo
        echo "sbatch --dependency=afterok:JOBID ${SBATCH_OPTIONS:-} --job-name=eulerlab-merge --wrap=\"$1 merge$shards --out $out/merged\""
        exit 0
    fi
    mkdir -p "$out"
    job=$("${array[@]}")
    # shellcheck disable=SC2086
    sbatch ${SBATCH_OPTIONS:-} --dependency=afterok:"${job%%;*}" --job-name=eulerlab-merge \
        --wrap="$(printf '%q' "$1") merge$shards --out $(printf '%q' "$out/merged")"
    ;;
shard)
    [ $# -ge 2 ] || usage
    out=$1
    shift
    k=${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task (SLURM_ARRAY_TASK_ID unset)}
    n=${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT unset (Slurm 20.11 or later sets it)}
    exec "$@" --shard "$k/$n" --out "$out/shard-$k" --threads "${SLURM_CPUS_PER_TASK:-1}"
    ;;
*) usage ;;
esac
