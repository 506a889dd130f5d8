# Which shaping rule? (issue 12, question 2), the novelty bonus: every objective + 0.1 x the mean
# distance of the flattened joint trajectory to its 15 nearest neighbours among the population
# and an archive of 500 past behaviours (the rule's defaults; not tuned), against plain NSGA-II,
# on the problems of shaping-rules.yaml (wall-8, wall-16, exp2-temporal). Split off that study
# only for its cost (a trial here takes about 7 times a bonus trial: 75 x 575 distances in 100
# dimensions per generation); seeds and settings are the same, so its `none` trials are the
# same trials. Table 1 settings, reference (-1, -1).
# Run here: seeds 1..20, 5000 generations (120 trials). A cluster should use
#   seeds: 1..30
#   budget: {generations: 10000}
name: novelty-trajectory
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
shaping:
  - none
  - novelty-bonus:k=15,weight=0.1
budget: {generations: 5000}
seeds: 1..20
baseline: none
log_every: 10
