# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.1.0
name: team-size
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
baseline: nsga2 none
log_every: 10
plugins: []
configurations:
  - id: 5585b697bdc25f8c
    problem: exp1-wall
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
      generations: 2500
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
  - id: bb582a622eff5aa3
    problem: exp1-wall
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
      generations: 2500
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
  - id: c380ae1c32f75d70
    problem: exp1-wall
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
      generations: 2500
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
  - id: b631a9548c9054aa
    problem: exp1-wall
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
      generations: 2500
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
  - id: 91b152bf8079561e
    problem: exp1-wall-3rovers
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-3rovers-c87ae6e2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 2ccd7231c09e5996
    problem: exp1-wall-3rovers
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-3rovers-c87ae6e2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 8dfcfba534535059
    problem: exp1-wall-3rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-3rovers-c87ae6e2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: b54dfc1962ef5c2e
    problem: exp1-wall-3rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-3rovers-c87ae6e2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 2db936957b4f50fe
    problem: exp1-wall-4rovers
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-4rovers-bc3ba687.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 14675d6433bc5914
    problem: exp1-wall-4rovers
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-4rovers-bc3ba687.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 74f2e6692dca5802
    problem: exp1-wall-4rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp1-wall-4rovers-bc3ba687.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: d73b229a3799567a
    problem: exp1-wall-4rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-4rovers-bc3ba687.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: f66e2b2d547952c7
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 2937f400b7dd5da5
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: da34371ff5025987
    problem: exp2-temporal
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 0ed2302e45865a28
    problem: exp2-temporal
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 245aeb58edcd531e
    problem: exp2-temporal-3rovers
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp2-temporal-3rovers-37142f08.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 2dc9880e717a5bd0
    problem: exp2-temporal-3rovers
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-3rovers-37142f08.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 1c4a290d261f51b8
    problem: exp2-temporal-3rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp2-temporal-3rovers-37142f08.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 500dd7b51d0b538f
    problem: exp2-temporal-3rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-3rovers-37142f08.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 42a9b5bd94165711
    problem: exp2-temporal-4rovers
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp2-temporal-4rovers-552c36fe.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: a1b258b3e4b5563e
    problem: exp2-temporal-4rovers
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-4rovers-552c36fe.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: keep
      generations: 2500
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
  - id: 4b140462bfc551f1
    problem: exp2-temporal-4rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last none
    settings:
      scenario: scenarios/exp2-temporal-4rovers-552c36fe.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
  - id: 8a39243ff58d5ea0
    problem: exp2-temporal-4rovers
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-4rovers-552c36fe.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2
      population: 75
      archive: 0
      survival: crowding
      duplicates: last
      generations: 2500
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
