# Which shaping rule? (issue 12, question 2; the answer: docs/results/shaping-comparison.md).
# On the wall sweep's two informative walls, wall-8 (exp1-wall-short.yaml: plain NSGA-II
# sometimes escapes to the far POIs) and wall-16 (exp1-wall.yaml, the paper's: it never does),
# and on exp2-temporal.yaml: the paper's entropy bonus (beta 0.05, k = 5, proxy estimator)
# against the same bonus with the Kozachenko-Leonenko estimator, with beta decaying linearly to
# 0 and the entropy as an extra objective, each under plain NSGA-II and under NSGA-II with
# duplicates: last (the control without behaviour information). The novelty bonus on the
# trajectory is in novelty-trajectory.yaml (a trial of it costs about 7 of these, so it was split
# off, before any result was seen, to fit the 2-core machine); the floor-1e-3 variant is in
# wall-sweep.yaml. Design fixed before the run.
# Table 1 settings (population 75, policy mutation 0.75 / 0.5, no crossover), reference (-1, -1).
# Run here: seeds 1..20, 5000 generations (600 trials, about 25 minutes on 2 idle cores). A cluster should use
#   seeds: 1..30
#   budget: {generations: 10000}
name: shaping-rules
problems:
  - name: wall-8
    scenario: ../../../problems/rover/scenarios/exp1-wall-short.yaml
    reference_point: [-1, -1]
  - name: wall-16
    scenario: ../../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal
    scenario: ../../../problems/rover/scenarios/exp2-temporal.yaml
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
  - entropy-bonus:beta=0.05,k=5,estimator=kl
  - entropy-bonus:beta=0.05,k=5,schedule=linear
  - entropy-objective:k=5
budget: {generations: 5000}
seeds: 1..20
baseline: nsga2 none
log_every: 10
