# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.1.0
name: shaping-rules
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
  - id: 70557455e87b5ed9
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 7a710c428af9528a
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: db88476f34b05a0d
    problem: wall-8
    algorithm: nsga2
    variant: nsga2 entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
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
  - id: 4644b5c3561b508b
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 5e85f4363b9157a4
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 32707a00423a55fb
    problem: wall-8
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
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
  - id: 09927b62e3945c24
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: e338783dab865419
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 59e2e41628a25a79
    problem: wall-16
    algorithm: nsga2
    variant: nsga2 entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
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
  - id: 6d8cc38053d35f14
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 4db301ea76115f58
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 6834fd9e360357ba
    problem: wall-16
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 42e968354ea354de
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
  - id: 403a3512f4215649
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
  - id: 46f4dae12e745368
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 1ae1caa8052b58c0
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 0a09681b41bb53d4
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 0988ebe733e25463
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
  - id: 33c2147815375411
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
  - id: da1829fd248651c9
    problem: exp2-temporal
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,estimator=kl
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
      shaping: entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: 6d316291f2435854
    problem: exp2-temporal
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-bonus:beta=0.05,k=5,schedule=linear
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
      shaping: entropy-bonus:beta=0.05,schedule=linear,k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
  - id: eba1631b27fb5a57
    problem: exp2-temporal
    algorithm: nsga2-dup-last
    variant: nsga2-dup-last entropy-objective:k=5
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
      shaping: entropy-objective:k=5,estimator=proxy,floor=1e-12
      refine: ""
      plugins: []
      seed: 0
      threads: 1
      reference_point: [-1, -1]
