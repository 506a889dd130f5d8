# moshape run configuration: `moshape run --config run.yaml` repeats it
moshape_version: 0.1.0
identity: 88a5f4929a5a5156
scenario: ""
problem: dtlz2
objectives: 0
variables: 0
algorithm: nsga2
population: 8
archive: 0
survival: crowding
generations: 2
evaluations: 0
crossover: sbx
crossover_probability: 0.9
crossover_eta: 20
mutation: polynomial
mutation_probability: 0
mutation_eta: 20
mutation_rate: 0.75
mutation_scale: 0.5
shaping: novelty-bonus:k=3,weight=0.1,archive=500,add=2
refine: bobyqa:every=0,members=2,budget=10,rho=0.001,step=0.005,objectives=raw
plugins: []
seed: 1
threads: 1
reference_point: [1.1, 1.1, 1.1]
