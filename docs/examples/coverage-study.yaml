# docs/tutorials/shaping-rule.md: the coverage bonus (a plug-in) against no shaping and the
# paper's entropy bonus on Experiment 1, 5 seeds of 300 generations (seconds on one core).
# The plug-in and the scenario lie beside this file; relative paths are relative to it.
name: coverage
plugins: [libcoverage_bonus.so]
problems:
  - name: exp1-wall
    scenario: exp1-wall.yaml
    reference_point: [-1, -1]
shaping:
  - none
  - entropy-bonus:beta=0.05,k=5
  - coverage-bonus:weight=10,cell=1,width=20,height=20
budget: {generations: 300}
seeds: 1..5
baseline: none
