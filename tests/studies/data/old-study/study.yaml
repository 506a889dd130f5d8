# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.1.0
name: old-layout
seeds: [1, 2]
baseline: nsga2 none
log_every: 1
plugins: []
configurations:
  - id: dcb66cc609b056b7
    problem: zdt1
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 6
      algorithm: nsga2
      population: 12
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 10
      evaluations: 0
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
      reference_point: [1.1, 1.1]
  - id: 934e6c2fc3b75157
    problem: zdt1
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 6
      algorithm: nsga2
      population: 12
      archive: 0
      survival: pruning-crowding
      duplicates: last
      generations: 10
      evaluations: 0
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
      reference_point: [1.1, 1.1]
  - id: b5faf0932c845239
    problem: zdt1
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 6
      algorithm: spea2
      population: 12
      archive: 8
      survival: crowding
      duplicates: keep
      generations: 10
      evaluations: 0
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
      reference_point: [1.1, 1.1]
