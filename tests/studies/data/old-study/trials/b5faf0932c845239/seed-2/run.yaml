# moshape run configuration: `moshape run --config run.yaml` repeats it
moshape_version: 0.1.0
identity: 2f0d64316ad85630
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
seed: 2
threads: 1
reference_point: [1.1, 1.1]
