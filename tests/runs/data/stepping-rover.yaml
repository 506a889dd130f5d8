# The rover paths of the bit-identity digests: per-rover SBX, SPEA2, the objective rule.
name: stepping-rover
problems:
  - scenario: ../../../problems/rover/scenarios/exp2-temporal.yaml
algorithms:
  - {algorithm: nsga2, name: sbx-per-agent, crossover: sbx-per-agent}
  - {algorithm: spea2, name: spea2}
shaping: [none, 'entropy-objective:k=5']
settings: {population: 24}
