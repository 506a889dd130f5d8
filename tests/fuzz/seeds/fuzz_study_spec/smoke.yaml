# A tiny study for the tests and a first look: the paper's Experiment 1 scenario, no shaping vs
# the entropy bonus, 3 seeds of 200 generations (seconds on one core).
name: smoke
problems:
  - name: exp1-wall
    scenario: ../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
shaping:
  - none
  - entropy-bonus:beta=0.05,k=5
budget: {generations: 200}
seeds: 1..3
baseline: none
