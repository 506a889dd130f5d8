# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.2.0
name: novelty-trajectory
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
baseline: none
log_every: 10
plugins: []
configurations:
  - id: 36de071b8e5b5143
    problem: wall-8
    algorithm: nsga2
    variant: none
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: none
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: d4a2ced1565c5ef5
    problem: wall-8
    algorithm: nsga2
    variant: novelty-bonus:k=15,weight=0.1
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: novelty-bonus:k=15,weight=0.1,archive=500,add=2
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 28a698911fdc51b5
    problem: wall-16
    algorithm: nsga2
    variant: none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: none
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 6325383248b6507f
    problem: wall-16
    algorithm: nsga2
    variant: novelty-bonus:k=15,weight=0.1
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: novelty-bonus:k=15,weight=0.1,archive=500,add=2
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 42e968354ea354de
    problem: exp2-temporal
    algorithm: nsga2
    variant: none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: none
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 9248d16ceae35a03
    problem: exp2-temporal
    algorithm: nsga2
    variant: novelty-bonus:k=15,weight=0.1
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 5000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: novelty-bonus:k=15,weight=0.1,archive=500,add=2
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
