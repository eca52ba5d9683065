#!/usr/bin/env bash
# One task of the study's job array: shard K/N of the campaign, K and N from Slurm's array
# variables (SLURM_ARRAY_TASK_ID = 1..N, SLURM_ARRAY_TASK_COUNT = N; submit with
# --array=1-N). Runs without a scheduler too: set the two variables by hand.
#
#   OUT           output root (default out/slurm); this task writes OUT/shard-K
#   CURVEBRIDGE   the binary (default: curvebridge on PATH)
#   STUDY_ARGS    extra arguments of `curvebridge study` (e.g. "--config my.toml --jobs 4")
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?not set: run as an array task, or set it (1..N)}"
: "${SLURM_ARRAY_TASK_COUNT:?not set: run as an array task, or set it (N)}"
out="${OUT:-out/slurm}"
cb="${CURVEBRIDGE:-curvebridge}"
# Word splitting of STUDY_ARGS is intended.
# shellcheck disable=SC2086
exec "$cb" study ${STUDY_ARGS:-} --resume --no-learn \
    --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
    --out "${out}/shard-${SLURM_ARRAY_TASK_ID}"
