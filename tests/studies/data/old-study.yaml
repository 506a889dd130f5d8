name: old-layout
problems:
  - problem: zdt1
    variables: 6
algorithms:
  - {algorithm: nsga2, population: 12}
  - {algorithm: nsga2, name: nsga2-pcd, population: 12, survival: pruning-crowding, duplicates: last}
  - {algorithm: spea2, population: 12, archive: 8}
shaping: [none]
budget: {generations: 10}
seeds: 1..2
settings: {threads: 1}
