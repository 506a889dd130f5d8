# moshape study, resolved: every configuration with all its settings. `moshape study study.yaml --out DIR` reruns it anywhere
moshape_version: 0.2.0
name: algorithms
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
baseline: nsga2 none
log_every: 10
plugins: []
configurations:
  - id: 046d16cb7d865cd1
    problem: zdt1
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 1b5ad078d09f55ba
    problem: zdt1
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 82d5137e2802528d
    problem: zdt1
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: spea2:archive=120
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: aa0cdeab4c495cf9
    problem: zdt1
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 82195baa710b593d
    problem: zdt1
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 05da6e0df9835a4f
    problem: zdt1
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 24b6d2e4fad75e90
    problem: zdt1
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: e029606952815385
    problem: zdt1
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: ""
      problem: zdt1
      objectives: 2
      variables: 30
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 3fc3aa3cf23353da
    problem: zdt2
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: d981d119280b5f38
    problem: zdt2
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 40f1b56290ce56c5
    problem: zdt2
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: spea2:archive=120
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 1e740b3aae8452a2
    problem: zdt2
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 5801391aca82544f
    problem: zdt2
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 19a13b1572c557da
    problem: zdt2
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: acccb7eba2e35fda
    problem: zdt2
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: b7654e488d255321
    problem: zdt2
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: ""
      problem: zdt2
      objectives: 2
      variables: 30
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: af31ce72858c56dc
    problem: zdt3
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 3e64c90a5ba65ab1
    problem: zdt3
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 9c860422329d5ffd
    problem: zdt3
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: spea2:archive=120
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 905b8d6d2a655465
    problem: zdt3
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 89ebc33f7fdd5834
    problem: zdt3
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: cfff756c171e5b52
    problem: zdt3
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: a4d64fc13d345bb3
    problem: zdt3
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 3cba131a26635d47
    problem: zdt3
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: ""
      problem: zdt3
      objectives: 2
      variables: 30
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 3657f6b75dd95aa0
    problem: dtlz2-m3
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 10da03213f215890
    problem: dtlz2-m3
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 16f3c2fe8a8b53fd
    problem: dtlz2-m3
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: spea2:archive=120
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 09216922915454c8
    problem: dtlz2-m3
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 2e4cf91fbd6653da
    problem: dtlz2-m3
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: e71bcb692b115d78
    problem: dtlz2-m3
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 0b3ebbae15b1596e
    problem: dtlz2-m3
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 481e640863c55f49
    problem: dtlz2-m3
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: ""
      problem: dtlz2
      objectives: 3
      variables: 12
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 120
      generations: 0
      evaluations: 30000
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
  - id: 0fdc0194790d5f24
    problem: exp1-wall
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 654685d56cb15743
    problem: exp1-wall
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: db73cc4d426d5802
    problem: exp1-wall
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 16a463fd93985769
    problem: exp1-wall
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: spea2:archive=76
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 979d0df38ad15cc6
    problem: exp1-wall
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 292d0f3fd0a25f70
    problem: exp1-wall
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: a9a4298748c85a74
    problem: exp1-wall
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: de71d95dc9895d0c
    problem: exp1-wall
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 9760d6caf52e50a0
    problem: exp1-wall
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: scenarios/exp1-wall-2e539869.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 055985a0d9825efc
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 3f8fa24847c05d77
    problem: exp2-temporal
    algorithm: nsga2
    variant: nsga2 entropy-bonus:beta=0.05,k=5
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
      checkpoint_every: 0
      reference_point: [-1, -1]
  - id: fab136845d9c5116
    problem: exp2-temporal
    algorithm: nsga2-pcd
    variant: nsga2-pcd none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: nsga2:survival=pruning-crowding,duplicates=keep
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 5da950c1f6935434
    problem: exp2-temporal
    algorithm: spea2
    variant: spea2 none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: spea2:archive=76
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 2a5358ed5fa65845
    problem: exp2-temporal
    algorithm: pagmo-nsga2
    variant: pagmo-nsga2 none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-nsga2:cr=0.95,eta_c=10,m=0.01,eta_m=50
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 2725dfc5314c5384
    problem: exp2-temporal
    algorithm: pagmo-moead
    variant: pagmo-moead none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-moead:weight_generation=grid,decomposition=tchebycheff,neighbours=20,CR=1,F=0.5,eta_m=20,realb=0.9,limit=2,preserve_diversity=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 9c4d15d1b3a554f0
    problem: exp2-temporal
    algorithm: pagmo-nspso
    variant: pagmo-nspso none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-nspso:omega=0.6,c1=2,c2=2,chi=1,v_coeff=0.5,leader_selection_range=60,diversity_mechanism=crowding-distance,memory=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 54979ad547875b09
    problem: exp2-temporal
    algorithm: pagmo-maco
    variant: pagmo-maco none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-maco:ker=63,q=1,threshold=1,n_gen_mark=7,evalstop=100000,focus=0,memory=true
      population: 76
      generations: 0
      evaluations: 250000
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
  - id: 866422ccd2955df9
    problem: exp2-temporal
    algorithm: pagmo-ihs
    variant: pagmo-ihs none
    settings:
      scenario: scenarios/exp2-temporal-0811b1c2.yaml
      problem: rover
      objectives: 0
      variables: 0
      algorithm: pagmo-ihs:phmcr=0.85,ppar_min=0.35,ppar_max=0.99,bw_min=1e-05,bw_max=1
      population: 76
      generations: 0
      evaluations: 250000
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
