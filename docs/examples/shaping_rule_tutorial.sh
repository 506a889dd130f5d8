#!/bin/sh
# docs/tutorials/shaping-rule.md, run by ctest: lists the plug-in's rule, runs the coverage
# study and its report. Usage: shaping_rule_tutorial.sh MOSHAPE PLUGIN.so SOURCE_DIR WORK_DIR
set -eu
binary=$1 plugin=$2 source=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$plugin" libcoverage_bonus.so
cp "$source/docs/examples/coverage-study.yaml" "$source/problems/rover/scenarios/exp1-wall.yaml" .
moshape() { "$binary" "$@"; }
# [tutorial:shapers]
moshape shapers --plugin ./libcoverage_bonus.so
# [tutorial:shapers]
# [tutorial:study]
moshape study coverage-study.yaml --out coverage-study --jobs 2
moshape report coverage-study
# [tutorial:study]
test -s coverage-study/report/report.md
grep -q "coverage-bonus" coverage-study/report/report.md
