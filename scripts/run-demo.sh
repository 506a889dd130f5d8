#!/usr/bin/env bash
# The main job (for now): builds the moshape command and demonstrates `moshape hv` and
# `moshape entropy` on generated data, timing the computation, then two short `moshape run`s.
# Output lands in demo-output/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/setup.sh"
moshape_ensure_packages

build="$MOSHAPE_ROOT/build/app"
moshape_build "$build" -DCMAKE_BUILD_TYPE=Release -DMOSHAPE_BUILD_TESTS=OFF \
  -DMOSHAPE_BUILD_BENCHMARKS=OFF -DMOSHAPE_BUILD_DOCS=OFF
moshape="$build/cli/moshape"
out="$MOSHAPE_ROOT/demo-output"
mkdir -p "$out"

echo
echo "== Exact hypervolume of mutually non-dominated sets (1 - |x|/||x||, x ~ N(0,1)^m)"
for case in "2 1000000" "3 100000" "4 10000" "5 1000" "8 100" "10 100"; do
  set -- $case
  m="$1"
  n="$2"
  file="$out/sphere-m$m-n$n.txt"
  "$moshape" generate --kind sphere -n "$n" -m "$m" --seed 1 > "$file"
  reference="$(printf '1.1 %.0s' $(seq "$m"))"
  value="$("$moshape" hv -r "$reference" --time "$file" 2> "$out/hv-time.txt")"
  echo "m=$m n=$n  hypervolume=$value  $(cat "$out/hv-time.txt")"
done

echo
echo "== kNN entropy: 10000 joint trajectories of 2 rovers (N=25 samples, d=4), k=5"
"$moshape" generate --kind gaussian -n 25 -m 4 --sets 10000 --seed 2 > "$out/trajectories.txt"
"$moshape" entropy -k 5 --time "$out/trajectories.txt" > "$out/entropy-proxy.txt" 2> "$out/entropy-time.txt"
echo "first estimates: $(head -3 "$out/entropy-proxy.txt" | tr '\n' ' ')"
echo "estimates: $(wc -l < "$out/entropy-proxy.txt")  $(cat "$out/entropy-time.txt")"

echo
echo "== Kozachenko-Leonenko estimator vs the analytic entropy of N(0, I_3), N = 100000"
"$moshape" generate --kind gaussian -n 100000 -m 3 --seed 3 > "$out/gaussian-3d.txt"
estimate="$("$moshape" entropy --estimator kl -k 5 --time "$out/gaussian-3d.txt" 2> "$out/entropy-time.txt")"
analytic="$(python3 -c 'import math; print(1.5 * math.log(2 * math.pi * math.e))')"
echo "estimate=$estimate  analytic=$analytic  $(cat "$out/entropy-time.txt")"

echo
echo "== NSGA-II on ZDT1 (population 100, 250 generations, seed 1): no shaping vs novelty bonus"
for shaping in none novelty-bonus:k=15,weight=0.1; do
  run_dir="$out/run-zdt1-${shaping%%:*}"
  rm -rf "$run_dir"
  "$moshape" run --problem zdt1 --algorithm nsga2 --population 100 --generations 250 --seed 1 \
    --shaping "$shaping" --threads 1 --out "$run_dir" | tr '\n' ' '
  echo " ($shaping; files in $run_dir)"
done

echo
echo "== The paper's Experiment 1 (rover team, wall), 500 generations of Table 1 settings, beta 0.05"
rover_dir="$out/run-exp1-wall"
rm -rf "$rover_dir"
"$moshape" run --scenario "$MOSHAPE_ROOT/problems/rover/scenarios/exp1-wall.yaml" \
  --generations 500 --shaping entropy-bonus:beta=0.05,k=5 --seed 1 --out "$rover_dir" | tr '\n' ' '
echo
"$moshape" render --scenario "$MOSHAPE_ROOT/problems/rover/scenarios/exp1-wall.yaml" \
  --run "$rover_dir" --out "$out/exp1-wall.png"
echo
echo "moshape: demo done; inputs and outputs are in $out"
