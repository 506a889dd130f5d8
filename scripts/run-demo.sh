#!/usr/bin/env bash
# The main job: builds the moshape command, runs the comparative study studies/specs/demo.yaml
# (the paper's two rover experiments, no entropy bonus against beta = 0.05, 10 seeds of 2 000
# generations; its time is in the README) and writes its report. The study resumes if it was
# interrupted; its directory is demo-output/demo-study.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/setup.sh"
moshape_ensure_packages

build="$MOSHAPE_ROOT/build/app"
moshape_build "$build" -DCMAKE_BUILD_TYPE=Release -DMOSHAPE_BUILD_TESTS=OFF \
  -DMOSHAPE_BUILD_BENCHMARKS=OFF -DMOSHAPE_BUILD_DOCS=OFF
moshape="$build/cli/moshape"
out="$MOSHAPE_ROOT/demo-output"
study="$out/demo-study"
mkdir -p "$out"

echo
echo "== moshape study studies/specs/demo.yaml --out $study"
"$moshape" study "$MOSHAPE_ROOT/studies/specs/demo.yaml" --out "$study" --jobs "$MOSHAPE_JOBS"

echo
echo "== moshape report $study"
"$moshape" report "$study"

echo
echo "moshape: demo done; the report is $study/report/report.md"
