#!/bin/bash
# Side-by-side timing of two builds of a Google Benchmark program on a noisy
# machine: runs A and B alternately, ROUNDS times each, 3 repetitions per run,
# and prints every run's median wall time per binary.
#   scripts/bench_ab.sh FILTER ROUNDS BINARY_A BINARY_B
# e.g. scripts/bench_ab.sh 'BM_EncodePair640x480/threads:1' 5 /tmp/old/bench_encoder build/release/tests/bench/bench_encoder
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 FILTER ROUNDS BINARY_A BINARY_B" >&2; exit 2
fi
filter=$1; rounds=$2; a=$3; b=$4
for _ in $(seq "$rounds"); do
  for x in "$a" "$b"; do
    v=$("$x" --benchmark_filter="$filter" --benchmark_repetitions=3 \
          --benchmark_report_aggregates_only=true 2>/dev/null | awk '/median/ {print $2; exit}')
    echo "$x ${v:-failed}"
  done
done | awk '{runs[$1] = runs[$1] " " $2} END {for (k in runs) print k ":" runs[k]}'
