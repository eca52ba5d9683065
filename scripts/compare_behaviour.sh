#!/usr/bin/env bash
# Compare the behaviour of two curvebridge binaries exactly: `verify --json`, several
# `simulate --json` cases, a small `study` subset and the FMUs' text content
# (modelDescription.xml, resources, documentation, system.ssd). Wall-clock figures are
# removed before the comparison; every other byte must agree.
#
# Usage: scripts/compare_behaviour.sh BASELINE_BIN NEW_BIN [BASELINE_LIB_DIR NEW_LIB_DIR]
#   The lib dirs hold libcurvebridge_fmu_{bridge,train}.so for `curvebridge fmu`
#   (default: next to each binary); the FMU part is skipped when they are missing.
# Prints "identical" and exits 0, or the differences and exits 1.
set -euo pipefail

if [ $# -lt 2 ]; then
    sed -n 2,10p "$0" >&2
    exit 2
fi
base_bin=$1
new_bin=$2
base_lib=${3:-$(dirname "$base_bin")}
new_lib=${4:-$(dirname "$new_bin")}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Remove every JSON key that holds a wall-clock figure.
strip_json() {
    python3 -c '
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if "wall" not in k}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
print(json.dumps(strip(json.load(sys.stdin)), indent=1, sort_keys=True))
'
}

# The simulate cases: arc bridge, tangent bridge, several spans, one span without
# irregularity, the whole train, another seed and dt.
simulate_cases=(
    "--span 32 --pier-height 20 --radius 400 --speed 60 --irregularity-class 5"
    "--bridge B01 --speed 80 --irregularity-class 5"
    "--bridge B16 --speed 70 --irregularity-class 5 --seed 3"
    "--span 24 --pier-height 12 --radius 500 --spans 4 --speed 40 --irregularity-class 5"
    "--span 20 --spans 1 --radius 300 --speed 50 --irregularity-class 0"
    "--span 16 --spans 3 --pier-height 8 --radius 600 --speed 80 --irregularity-class 5 --whole-train --dt 0.0005"
)

run_all() {
    local bin=$1 lib=$2 out=$3
    mkdir -p "$out"
    "$bin" verify --json | strip_json >"$out/verify.json"
    local i=0
    for c in "${simulate_cases[@]}"; do
        # shellcheck disable=SC2086
        "$bin" simulate $c --json | strip_json >"$out/simulate_$i.json"
        i=$((i + 1))
    done
    "$bin" modal --bridge B07 --json >"$out/modal_B07.json"
    "$bin" modal --span 24 --pier-height 12 --radius 400 --json >"$out/modal_L24.json"
    "$bin" study --quick --no-learn --jobs 2 --out "$out/study" >/dev/null 2>&1
    for f in "$out"/study/cases/*.json "$out"/study/study.json; do
        strip_json <"$f" >"$f.stripped" && mv "$f.stripped" "$f"
    done
    # report.md carries the wall times of the run: drop those lines only.
    grep -v -i 'wall time\|solver time' "$out/study/report.md" >"$out/study/report.md.s"
    mv "$out/study/report.md.s" "$out/study/report.md"
    rm -rf "$out/study/figures"
    if [ -e "$lib/libcurvebridge_fmu_bridge.so" ] && [ -e "$lib/libcurvebridge_fmu_train.so" ]; then
        "$bin" fmu --out "$out/fmu" --lib-dir "$lib" >/dev/null
        for f in bridge train; do
            mkdir -p "$out/fmu/$f"
            (cd "$out/fmu/$f" && unzip -q "../$f.fmu" && rm -rf binaries)
            rm "$out/fmu/$f.fmu"
        done
        mkdir -p "$out/fmu/system"
        (cd "$out/fmu/system" && unzip -q ../system.ssp && rm -f resources/*.fmu)
        rm "$out/fmu/system.ssp"
    else
        echo "note: no FMU libraries in $lib; FMU part skipped" >&2
    fi
}

run_all "$base_bin" "$base_lib" "$work/base" &
base_pid=$!
run_all "$new_bin" "$new_lib" "$work/new"
wait "$base_pid"

if diff -r "$work/base" "$work/new" >"$work/diff.txt"; then
    echo "identical ($(find "$work/new" -type f | wc -l) files: verify, ${#simulate_cases[@]} simulate cases, 2 modal, study --quick, FMU texts)"
else
    head -100 "$work/diff.txt"
    echo "DIFFERENT"
    exit 1
fi
