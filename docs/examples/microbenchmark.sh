#!/bin/sh
# docs/tutorials/microbenchmark.md, run by ctest with short minimum times (MIN_TIME); the
# tutorial's numbers come from the same commands with the defaults.
# Usage: microbenchmark.sh MOSHAPE BENCHMARK_DIR WORK_DIR
set -eu
binary=$1 benchmarks=$2 work=$3
MIN_TIME=${MIN_TIME:-0.5}
rm -rf "$work" && mkdir -p "$work" && cd "$work"
moshape() { "$binary" "$@"; }
# [tutorial:hv-time]
moshape generate --kind sphere -n 100000 -m 3 --seed 1 > front.txt
moshape hv -r "1.1 1.1 1.1" --time front.txt
# [tutorial:hv-time]
# [tutorial:entropy-time]
moshape generate --kind gaussian -n 10000 -m 3 --seed 1 > samples.txt
moshape entropy -k 5 --time samples.txt
moshape entropy -k 5 --search brute-force --time samples.txt
# [tutorial:entropy-time]
cd "$benchmarks"
# [tutorial:list]
./bench_hypervolume --benchmark_list_tests | head -3
# [tutorial:list]
# [tutorial:filter]
./bench_hypervolume --benchmark_filter='n:10000/m:3$' \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_min_time=$MIN_TIME
# [tutorial:filter]
# [tutorial:entropy]
./bench_entropy --benchmark_filter='BM_EntropySmall/25/4$' --benchmark_min_time=$MIN_TIME
# [tutorial:entropy]
# [tutorial:ratio]
./bench_hypervolume --benchmark_filter='n:1000/m:5$' --benchmark_repetitions=5 \
    --benchmark_enable_random_interleaving=true --benchmark_min_time=$MIN_TIME \
    --benchmark_out="$work/hv.json" --benchmark_out_format=json > /dev/null
python3 - "$work/hv.json" <<'PYTHON'
import json, statistics, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b["run_type"] == "iteration"]
times = {}
for b in runs:
    times.setdefault(b["run_name"].split("/")[0], []).append(b["cpu_time"])
ours = statistics.median(times["BM_moshape"])
print("moshape median %.3f ms over %d repetitions" % (ours, len(times["BM_moshape"])))
if "BM_pagmo2" in times:
    print("pagmo2 / moshape: %.2f" % (statistics.median(times["BM_pagmo2"]) / ours))
PYTHON
# [tutorial:ratio]
