#!/usr/bin/env bash
# The dependent job after the array: join every OUT/shard-K into OUT/study (dataset.csv,
# report, figures) and, when the campaign is complete, run the learning stage on it.
#
#   OUT           output root (default out/slurm)
#   CURVEBRIDGE   the binary (default: curvebridge on PATH)
#   MERGE_ARGS    extra arguments of `curvebridge merge` (e.g. "--no-learn")
set -euo pipefail
out="${OUT:-out/slurm}"
cb="${CURVEBRIDGE:-curvebridge}"
shopt -s nullglob
shards=("${out}"/shard-*)
if [ "${#shards[@]}" -eq 0 ]; then
    echo "error: no ${out}/shard-* folders to merge" >&2
    exit 1
fi
# shellcheck disable=SC2086
exec "$cb" merge "${shards[@]}" --out "${out}/study" ${MERGE_ARGS:-}
