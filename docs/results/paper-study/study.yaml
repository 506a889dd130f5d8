# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.1.0
name: paper
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30]
baseline: entropy-bonus:beta=0,k=5
log_every: 10
plugins: []
configurations:
  - id: b0550e24bf3a5d6d
    problem: exp1-wall
    algorithm: nsga2
    variant: entropy-bonus:beta=0,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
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
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 52e14ab0e90d57c5
    problem: exp1-wall
    algorithm: nsga2
    variant: entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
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
  - id: d4fc9854b88f521f
    problem: exp1-wall
    algorithm: nsga2
    variant: entropy-bonus:beta=0.1,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.1,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 93895a2f8b105108
    problem: exp1-wall
    algorithm: nsga2
    variant: entropy-bonus:beta=0.25,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.25,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 9b5c596a347b5ed8
    problem: exp1-wall
    algorithm: nsga2
    variant: entropy-bonus:beta=0.5,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.5,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 148361ec40a65560
    problem: exp2-temporal
    algorithm: nsga2
    variant: entropy-bonus:beta=0,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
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
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 04d65b70a2045f0d
    problem: exp2-temporal
    algorithm: nsga2
    variant: entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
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
  - id: 016eecf43a0d503f
    problem: exp2-temporal
    algorithm: nsga2
    variant: entropy-bonus:beta=0.1,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.1,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 14267dd6e2bd575a
    problem: exp2-temporal
    algorithm: nsga2
    variant: entropy-bonus:beta=0.25,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.25,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 6d3a1c3c1fb95067
    problem: exp2-temporal
    algorithm: nsga2
    variant: entropy-bonus:beta=0.5,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      generations: 10000
      evaluations: 0
      crossover: none
      crossover_probability: 0.9
      crossover_eta: 20
      mutation: policy
      mutation_probability: 0
      mutation_eta: 20
      mutation_rate: 0.75
      mutation_scale: 0.5
      shaping: entropy-bonus:beta=0.5,schedule=constant,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
