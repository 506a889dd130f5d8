#!/bin/sh
# docs/tutorials/reproduce-the-paper.md, run by ctest on the smoke spec (the paper's spec takes
# 12-15 minutes on 2 cores; the commands are the same).
# Usage: reproduce_paper.sh MOSHAPE SOURCE_DIR WORK_DIR
set -eu
binary=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cp -r "$source/studies" "$source/problems" "$work/"
cd "$work"
moshape() { "$binary" "$@"; }
# [tutorial:run]
moshape study studies/specs/smoke.yaml --out runs/smoke --jobs 2
moshape report runs/smoke
# [tutorial:run]
test -s runs/smoke/report/report.md
# [tutorial:extend]
sed 's/^seeds: 1\.\.3$/seeds: 1..5/' studies/specs/smoke.yaml > studies/specs/smoke-5.yaml
moshape study studies/specs/smoke-5.yaml --out runs/smoke || echo "refused: the seeds changed"
moshape study studies/specs/smoke-5.yaml --out runs/smoke --extend --jobs 2
moshape report runs/smoke
# [tutorial:extend]
test -d runs/smoke/trials && test "$(ls -d runs/smoke/trials/*/seed-5 | wc -l)" -eq 2
# The Slurm script runs outside Slurm too: one rank on this machine.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if command -v mpirun > /dev/null; then
  MOSHAPE="$binary" bash "$source/docs/examples/slurm-study.sh" studies/specs/smoke.yaml runs/slurm
  test -s runs/slurm/report/report.md
fi
