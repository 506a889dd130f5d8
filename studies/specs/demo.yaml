# The paper's two experiments at a size for a first look (its time: see the README): no
# bonus (beta = 0) against the paper's beta = 0.05, 10 seeds of 2 000 generations of the
# Table 1 settings, reference point (-1, -1). The full protocol is paper.yaml.
name: demo
problems:
  - name: exp1-wall
    scenario: ../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
  - name: exp2-temporal
    scenario: ../../problems/rover/scenarios/exp2-temporal.yaml
    reference_point: [-1, -1]
shaping:
  - entropy-bonus:beta=[0,0.05],k=5
budget: {generations: 2000}
seeds: 1..10
baseline: entropy-bonus:beta=0,k=5
log_every: 10
