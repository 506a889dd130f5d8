# The paper's whole protocol: both experiments, beta in {0, 0.05, 0.1, 0.25, 0.5} (the entropy
# bonus of every objective, k = 5), seeds 1..30 for both (the paper ran only 3 for Experiment
# 2), 10 000 generations of the Table 1 settings (population 75, policy mutation 0.75 / 0.5,
# no crossover: the defaults of a scenario), hypervolume reference point (-1, -1).
# 300 trials; about 12-15 minutes on 2 cores. Logs every 10th generation (and the last).
name: paper
problems:
  - name: exp1-wall
    scenario: ../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal
    scenario: ../../problems/rover/scenarios/exp2-temporal.yaml
    reference_point: [-1, -1]
shaping:
  - entropy-bonus:beta=[0,0.05,0.1,0.25,0.5],k=5
budget: {generations: 10000}
seeds: 1..30
baseline: entropy-bonus:beta=0,k=5
log_every: 10
