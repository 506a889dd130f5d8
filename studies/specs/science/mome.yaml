# Does an archive over behaviour niches reach the far POIs where the entropy bonus does not?
# MOME (64 cells over the team's final positions, fronts of 50, batches of 100: QDax's example)
# against NSGA-II with beta = 0 and beta = 0.05 (the paper's bonus, k = 5), the novelty bonus at
# its defaults, and NSGA-II with duplicates: last (no behaviour information), on the wall sweep's
# four scenarios (wall-16 is exp1-wall.yaml). Table 1 settings (population 75, policy mutation
# 0.75 / 0.5, no crossover) and Table 1's evaluation budget: 75 + 75 x 10 000 = 750 075
# evaluations (MOME: its 75 initial policies, then 7 500 batches of 100). Reference (-1, -1).
# Fixed before any trial ran: seeds 1..20 for every arm; escape rates counted on the final front
# and on everything each algorithm keeps at the end (MOME's archive, NSGA-II's population).
name: mome
problems:
  - name: wall-8
    scenario: ../../../problems/rover/scenarios/exp1-wall-short.yaml
    reference_point: [-1, -1]
    descriptor: final-positions
  - name: wall-12
    scenario: ../../../problems/rover/scenarios/exp1-wall-medium.yaml
    reference_point: [-1, -1]
    descriptor: final-positions
  - name: wall-16
    scenario: ../../../problems/rover/scenarios/exp1-wall.yaml
    reference_point: [-1, -1]
    descriptor: final-positions
  - name: wall-18
    scenario: ../../../problems/rover/scenarios/exp1-wall-long.yaml
    reference_point: [-1, -1]
    descriptor: final-positions
algorithms:
  - name: mome
    algorithm: mome
    shaping: [none]
  - name: nsga2
    algorithm: nsga2
    shaping:
      - {name: "β = 0", shaping: "entropy-bonus:beta=0,k=5"}
      - {name: "β = 0.05", shaping: "entropy-bonus:beta=0.05,k=5"}
      - {name: novelty, shaping: "novelty-bonus:k=15,weight=0.1"}
  - name: nsga2-dup-last
    algorithm: nsga2
    duplicates: last
    shaping: [none]
budget: {evaluations: 750075}
seeds: 1..20
baseline: nsga2 β = 0
log_every: 100
