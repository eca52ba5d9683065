#!/usr/bin/env bash
# Submit the campaign as a Slurm job array of N shards and the merge job that waits for
# all of them. Run from the repository root on the cluster's login node:
#
#   N=16 OUT=$SCRATCH/cb bash examples/slurm/submit.sh
#
# Every job inherits OUT, CURVEBRIDGE, STUDY_ARGS and MERGE_ARGS (sbatch exports the
# environment). A failed or timed-out task can be resubmitted alone
# (sbatch --array=K examples/slurm/study-array.sbatch): shard.sh resumes its folder.
set -euo pipefail
n="${N:-8}"
export OUT="${OUT:-out/slurm}"
array=$(sbatch --parsable --array="1-${n}" examples/slurm/study-array.sbatch)
array="${array%%;*}"
merge=$(sbatch --parsable --dependency="afterok:${array}" examples/slurm/merge.sbatch)
echo "array job ${array} (${n} shards), merge job ${merge}; results in ${OUT}/study"
