# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.1.0
name: wall-sweep
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
baseline: nsga2 none
log_every: 10
plugins: []
configurations:
  - id: 36de071b8e5b5143
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      reference_point: [-1, -1]
  - id: f97b0520d26a5f8e
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 325df110c7de5c8b
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 4621a24d78fa5c80
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      reference_point: [-1, -1]
  - id: a0af7cfb9d735778
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: fd9f1c0abf1051b3
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-short-328d0ead.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 4f9a5cbfbce45514
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      reference_point: [-1, -1]
  - id: c667f879b7485439
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 2cef9db2ef175071
    problem: wall-12
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 8f2230414c3c57b4
    problem: wall-12
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      reference_point: [-1, -1]
  - id: 0b03be22b4895b05
    problem: wall-12
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 1c572031b0b954d7
    problem: wall-12
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-medium-0ce2dc53.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 28a698911fdc51b5
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      reference_point: [-1, -1]
  - id: ed83cb21e2fb5390
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: d235dc84c12a5770
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 71cb6521d65656d5
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      reference_point: [-1, -1]
  - id: d60dc76072465c35
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 996fbeae554a541d
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 2a01b351de615df0
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      reference_point: [-1, -1]
  - id: e6480cd935cf556c
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: fb23c50ecd5659b7
    problem: wall-18
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 694937741e6e5581
    problem: wall-18
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      reference_point: [-1, -1]
  - id: 55170942a21f573a
    problem: wall-18
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 9fb44179e0de5fe9
    problem: wall-18
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,floor=0.001
    settings:
      scenario: scenarios/exp1-wall-long-356abe03.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=0.001
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
