#!/usr/bin/env bash
# Compare builds of the passage bench on a shared machine: run each binary in turn, N
# rounds, and print each one's minimum CPU time. One binary's time varies by up to 1.6×
# from run to run on a shared virtual machine, so two builds are compared alternately,
# never one batch after the other.
#
#   cargo bench -p curvebridge-dynamics --bench simulate --no-run   # prints the binary
#   cp target/release/deps/simulate-<hash> /tmp/before               # then change, rebuild
#   scripts/ab_bench.sh 5 /tmp/before target/release/deps/simulate-<hash>
#
# BENCH_RUNS (default 3 here) is the number of runs inside each call of the bench.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 ROUNDS BENCH_BINARY..." >&2
  exit 2
fi
rounds=$1
shift
export BENCH_RUNS=${BENCH_RUNS:-3}
declare -A best
for _ in $(seq "$rounds"); do
  for b in "$@"; do
    cpu=$("$b" --bench | sed -n 's/.*(\([0-9.]*\) s CPU).*/\1/p')
    if [ -z "$cpu" ]; then
      echo "$b: no CPU time in its output" >&2
      exit 1
    fi
    best[$b]=$(awk -v a="${best[$b]:-inf}" -v c="$cpu" 'BEGIN { print (a == "inf" || c < a) ? c : a }')
  done
done
for b in "$@"; do
  echo "$b: minimum CPU ${best[$b]} s over $rounds rounds of $BENCH_RUNS runs"
done
