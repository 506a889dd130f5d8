# Which algorithm? moshape's NSGA-II (without shaping, with the paper's entropy bonus, with
# pruning-crowding survival), SPEA2 and pagmo2's five multi-objective algorithms (NSGA-II,
# MOEA/D-DE, NSPSO, MACO, IHS; pagmo2's own default parameters and operators, through the
# pagmo2 bridge), each at the same evaluation budget on the same problems and seeds.
# Design fixed before the run; the answer: docs/results/algorithm-comparison.md.
#
# Sizes: one population per problem for every algorithm. pagmo2's NSGA-II needs a multiple of
# 4 and MOEA/D's grid weights for 3 objectives a size C(H + 2, 2), so the synthetic problems use
# 120 (a multiple of 4 and C(16, 2)) and the rover 76 (Table 1's 75 rounded up to a multiple of
# 4). Budgets: 30 000 evaluations on the synthetic problems (250 populations of 120), 250 000 on
# the rover (a third of Table 1's 750 075; 3 288 generations of 76 after the first): one trial
# of each arm at a tenth of Table 1's budget, timed before the run, put a seed of both rover
# experiments at about 540 s of processor time at the full budget (pagmo2's IHS 85 s, MACO
# 64 s, NSGA-II 47 s: their operators, not the rover's episodes, take the time), which on two
# cores allows 20 seeds at a third of it.
# The entropy bonus (beta 0.05, k = 5) runs on the rover only: a synthetic problem's behaviour is
# one sample (its decision vector), which has no spread for the bonus to reward. pagmo2's
# algorithms take no shaping. Reference points: the synthetic problems' own, (-1, -1) on the
# rover. The synthetic problems also report IGD+ against their sampled true fronts.
# Seeds 1..20; that cost rules out 30.
name: algorithms
problems:
  - {problem: zdt1, population: 120, evaluations: 30000, generations: 0, shaping: none}
  - {problem: zdt2, population: 120, evaluations: 30000, generations: 0, shaping: none}
  - {problem: zdt3, population: 120, evaluations: 30000, generations: 0, shaping: none}
  - {problem: dtlz2, objectives: 3, population: 120, evaluations: 30000, generations: 0,
     shaping: none}
  - name: exp1-wall
    scenario: ../../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
    population: 76
    evaluations: 250000
    generations: 0
  - name: exp2-temporal
    scenario: ../../../problems/rover/scenarios/exp2-temporal.yaml
    reference_point: [-1, -1]
    population: 76
    evaluations: 250000
    generations: 0
algorithms:
  - {algorithm: nsga2, shaping: [none, "entropy-bonus:beta=0.05,k=5"]}
  - {algorithm: "nsga2:survival=pruning-crowding", name: nsga2-pcd}
  - spea2
  - pagmo-nsga2
  - pagmo-moead
  - pagmo-nspso
  - pagmo-maco
  - pagmo-ihs
shaping: [none]
seeds: 1..20
baseline: nsga2 none
log_every: 10
