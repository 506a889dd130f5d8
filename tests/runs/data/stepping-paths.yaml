# Code paths the shipped specs do not take, for the bit-identity digests of the stepping
# interface (tests/runs/test_stepping.cpp): refinement inside and after a run, both survivals,
# duplicates last, SPEA2, and per-rover SBX on a rover scenario.
name: stepping-paths
problems:
  - {problem: zdt1, variables: 8}
  - {problem: dtlz2, objectives: 3, variables: 7}
algorithms:
  - {algorithm: nsga2, name: nsga2}
  - {algorithm: nsga2, name: pcd-last, survival: pruning-crowding, duplicates: last}
  - {algorithm: spea2, name: spea2, archive: 16}
shaping: [none, 'entropy-bonus:beta=0.05,k=3']
refine: ['', 'bobyqa:every=10,members=3,budget=20', 'sbplx:members=2,budget=15']
settings: {population: 20}
