#!/bin/bash
# One point of a sweep per task of a Slurm job array (docs/sweeps.md): the arguments are those of
# `subtask sweep`, and the task runs point $SLURM_ARRAY_TASK_ID into the shared --out folder.
#   n=$(subtask sweep CONFIG --set ... --list | wc -l)
#   sbatch --array=0-$((n - 1)) examples/slurm/sweep_array.sh CONFIG --set ... --out DIR
# then, once every task has ended, `subtask sweep CONFIG --set ... --out DIR` writes the tables
# (and runs any point a failed task left). SUBTASK names the program (default: subtask on PATH).
#SBATCH --job-name=subtask-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?run me as a task of a job array (sbatch --array=0-N)}"
exec "${SUBTASK:-subtask}" sweep "$@" --point "$SLURM_ARRAY_TASK_ID" --quiet
