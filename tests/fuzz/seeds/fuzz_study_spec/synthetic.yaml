# NSGA-II against SPEA2, each without shaping and with a novelty bonus in decision space (the
# behaviour of a synthetic problem is its decision vector), on ZDT1-3 and 3-objective DTLZ2:
# population 100, 25 000 evaluations, seeds 1..30; the problems' own reference points.
name: synthetic
problems:
  - problem: zdt1
  - problem: zdt2
  - problem: zdt3
  - problem: dtlz2
    objectives: 3
algorithms:
  - algorithm: nsga2
  - algorithm: spea2
shaping:
  - none
  - novelty-bonus:k=15,weight=0.1
budget: {evaluations: 25000}
seeds: 1..30
baseline: nsga2 none
log_every: 5
