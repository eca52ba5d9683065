#!/usr/bin/env bash
# The array part: one shard per task (submit.sh passes --array=1-N).
#SBATCH --job-name=curvebridge-study
#SBATCH --cpus-per-task=4
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%A_%a.out
export STUDY_ARGS="${STUDY_ARGS:-} --jobs ${SLURM_CPUS_PER_TASK:-0}"
exec bash examples/slurm/shard.sh
