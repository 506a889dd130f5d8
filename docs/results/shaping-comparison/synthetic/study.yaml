# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.2.0
name: synthetic
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30]
baseline: nsga2 none
log_every: 5
plugins: []
configurations:
  - id: 6b9d6ac4a9665a7f
    problem: zdt1
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: 328ceed3d78d584d
    problem: zdt1
    algorithm: nsga2
    variant: nsga2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: 223e1c5f719658f5
    problem: zdt1
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: ea335613acec58b8
    problem: zdt1
    algorithm: spea2
    variant: spea2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: 1028b2ff0d6253a2
    problem: zdt2
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: d6e02627d5355fdb
    problem: zdt2
    algorithm: nsga2
    variant: nsga2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: bfc348e437ba5eb7
    problem: zdt2
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: d1f86bd6dd9b59cb
    problem: zdt2
    algorithm: spea2
    variant: spea2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1]
  - id: 8929bb7ba3a95ce6
    problem: zdt3
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [0.9370174833390829, 1.1773369011708994]
  - id: 5000937c4e1950fd
    problem: zdt3
    algorithm: nsga2
    variant: nsga2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [0.9370174833390829, 1.1773369011708994]
  - id: 169ab88da1815113
    problem: zdt3
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [0.9370174833390829, 1.1773369011708994]
  - id: 61510672f11d5935
    problem: zdt3
    algorithm: spea2
    variant: spea2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [0.9370174833390829, 1.1773369011708994]
  - id: f3d00abb88865c99
    problem: dtlz2-m3
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1, 1.1]
  - id: 5549355e126050d7
    problem: dtlz2-m3
    algorithm: nsga2
    variant: nsga2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1, 1.1]
  - id: c441b99961b3559c
    problem: dtlz2-m3
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1, 1.1]
  - id: 685cf833651256b8
    problem: dtlz2-m3
    algorithm: spea2
    variant: spea2 novelty-bonus:k=15,weight=0.1
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: spea2:archive=100
      population: 100
      generations: 0
      evaluations: 25000
      crossover: sbx
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: polynomial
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
      reference_point: [1.1, 1.1, 1.1]
