# Difficulty sweep of Experiment 1 (issue 12; the answer: docs/results/shaping-comparison.md).
# The wall of exp1-wall.yaml at lengths 8, 12, 16 (the paper's) and 18 (gaps of 6, 4, 2, 1 at
# each end): does the paper's entropy bonus help, does it help by escaping the local optimum
# (the report's escape rate: trials whose final front holds a member paid by a far POI), and
# does NSGA-II's own duplicate handling (duplicates: last, no behaviour information) give the
# same gain? Variants: {nsga2, nsga2 with duplicates: last} x {none, the paper's bonus at beta
# 0.05, k = 5, the same with floor 1e-3 (no log(1e-12) penalty on repeated positions)}.
# Table 1 settings (population 75, policy mutation 0.75 / 0.5, no crossover), reference (-1, -1).
# Run here: seeds 1..20, 5000 generations (480 trials, about 8-10 minutes on 2 cores).
# A cluster should use seeds 1..30 and 10 000 generations (the paper's budget):
#   seeds: 1..30
#   budget: {generations: 10000}
name: wall-sweep
problems:
  - name: wall-8
    scenario: ../../../problems/rover/scenarios/exp1-wall-short.yaml
    reference_point: [-1, -1]
  - name: wall-12
    scenario: ../../../problems/rover/scenarios/exp1-wall-medium.yaml
    reference_point: [-1, -1]
  - name: wall-16
    scenario: ../../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
  - name: wall-18
    scenario: ../../../problems/rover/scenarios/exp1-wall-long.yaml
    reference_point: [-1, -1]
algorithms:
  - algorithm: nsga2
    name: nsga2
  - algorithm: nsga2
    name: nsga2-dup-last
    duplicates: last
shaping:
  - none
  - entropy-bonus:beta=0.05,k=5
  - entropy-bonus:beta=0.05,k=5,floor=0.001
budget: {generations: 5000}
seeds: 1..20
baseline: nsga2 none
log_every: 10
