# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.2.0
name: mome
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
baseline: nsga2 β = 0
log_every: 100
plugins: []
configurations:
  - id: 6783375ac8b45a31
    problem: wall-8
    algorithm: mome
    variant: mome none
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: mome:cells=64,front=50,batch=100,cvt_samples=20000
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: final-positions
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 7ea985bff83d5790
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 β = 0
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: fa61f58fc826582c
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 β = 0.05
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: e9f79c40e4225ba4
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 novelty
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: c0b28d89f1c0566d
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=last
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 8e935ef34cb35a3e
    problem: wall-12
    algorithm: mome
    variant: mome none
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: mome:cells=64,front=50,batch=100,cvt_samples=20000
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: final-positions
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 53b275a866ec571b
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 β = 0
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: a9a1f6f986e658c6
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 β = 0.05
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: be68ce1e011f5d7e
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 novelty
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: d21e5b72f64450c6
    problem: wall-12
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=last
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: f0540da336c75c1f
    problem: wall-16
    algorithm: mome
    variant: mome none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: mome:cells=64,front=50,batch=100,cvt_samples=20000
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: final-positions
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: d222cc96c1665921
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 β = 0
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 03dcda6483a55076
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 β = 0.05
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: daba4ec26ea95a32
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 novelty
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: d956b926bf355221
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=last
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 4e285fca04105880
    problem: wall-18
    algorithm: mome
    variant: mome none
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: mome:cells=64,front=50,batch=100,cvt_samples=20000
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: final-positions
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: aa085cfcaf73503a
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 β = 0
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 0b141ee3c7d65cdf
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 β = 0.05
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 728cce9c7b745406
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 novelty
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: 3a3d4e2e783254d7
    problem: wall-18
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=last
      population: 75
      generations: 0
      evaluations: 750075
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
      descriptor: ""
      plugins: []
      seed: 0
      threads: 1
      checkpoint_every: 0
      reference_point: [-1, -1]
