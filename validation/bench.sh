#!/usr/bin/env bash
# make bench: Google Benchmark of the whole explicit step (1 and 2 threads, side by side in one
# run, 5 repetitions, medians reported) and of the LME kernel and neighbour search.
set -euo pipefail
build=${1:-build}
echo "machine: $(nproc) cores; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bin/otmsoil_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_counters_tabular=true "${@:2}"
