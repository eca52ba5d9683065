#!/usr/bin/env bash
# The dependent merge job (submit.sh chains it with --dependency=afterok:<array job>).
#SBATCH --job-name=curvebridge-merge
#SBATCH --cpus-per-task=2
#SBATCH --time=00:15:00
#SBATCH --output=slurm-%j-merge.out
exec bash examples/slurm/merge.sh
