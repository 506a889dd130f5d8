# Team size (issue 12, question 3; the answer: docs/results/shaping-comparison.md). Both of the
# paper's experiments with 2 rovers (exp1-wall.yaml, exp2-temporal.yaml), 3 and 4 (the
# *-3rovers / *-4rovers files: the same worlds, POIs and objectives, every exp1 POI and exp2's
# outer ring needing the whole team): does the effect of the paper's entropy bonus grow or
# shrink with the joint state's dimension (behaviour matrices of 25 x 4, 6, 8 and 22 x 4, 6,
# 8)? For exp1 the report's escape rate (final fronts holding a member paid by a far POI)
# tells whether any gain comes from escaping the local optimum. Variants: {nsga2, nsga2 with
# duplicates: last (the control without behaviour information)} x {none, the paper's bonus at
# beta 0.05, k = 5}.
# Table 1 settings (population 75, policy mutation 0.75 / 0.5, no crossover), reference (-1, -1).
# Run here: seeds 1..20, 2500 generations (480 trials, about 10 minutes on 2 cores). Timed
# with the installed binary, seed 1, 5000 generations, CPU time per trial (none / bonus):
# exp1 2.0 / 2.9 s (2 rovers), 3.8 / 7.1 s (3), 6.3 / 8.1 s (4); exp2 2.7 / 3.6 s, 4.3 / 4.8 s,
# 6.9 / 5.8 s; so one seed's 24 trials ~116 s at 5000 generations, 20 seeds at 2500 ~1160 s.
# A cluster should use seeds 1..30 and 10 000 generations (the paper's budget):
#   seeds: 1..30
#   budget: {generations: 10000}
name: team-size
problems:
  - name: exp1-wall
    scenario: ../../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
  - name: exp1-wall-3rovers
    scenario: ../../../problems/rover/scenarios/exp1-wall-3rovers.yaml
    reference_point: [-1, -1]
  - name: exp1-wall-4rovers
    scenario: ../../../problems/rover/scenarios/exp1-wall-4rovers.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal
    scenario: ../../../problems/rover/scenarios/exp2-temporal.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal-3rovers
    scenario: ../../../problems/rover/scenarios/exp2-temporal-3rovers.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal-4rovers
    scenario: ../../../problems/rover/scenarios/exp2-temporal-4rovers.yaml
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
budget: {generations: 2500}
seeds: 1..20
baseline: nsga2 none
log_every: 10
