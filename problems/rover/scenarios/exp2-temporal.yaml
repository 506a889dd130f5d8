# Experiment 2 of the paper: the temporal trade-off. An inner ring of 1-point POIs that one
# rover activates alone, an outer ring of 3-point POIs that need both rovers together; every POI
# pays once. Objective 1 is the reward of the first half of the episode, objective 2 the reward
# of the whole episode, and 24 steps are far too few to collect everything.
format: moshape-rover
name: exp2-temporal
world:
  size: [30, 30]
episode:
  steps: 24
sensors:
  mode: density
  poi_temperature: 2
  rover_temperature: 2
pois:
  - {name: inner-0, group: 0, location: [19.0000, 15.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-1, group: 0, location: [15.0000, 19.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-2, group: 0, location: [11.0000, 15.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-3, group: 0, location: [15.0000, 11.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: outer-0, group: 1, location: [24.2388, 18.8268], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-1, group: 1, location: [18.8268, 24.2388], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-2, group: 1, location: [11.1732, 24.2388], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-3, group: 1, location: [5.7612, 18.8268], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-4, group: 1, location: [5.7612, 11.1732], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-5, group: 1, location: [11.1732, 5.7612], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-6, group: 1, location: [18.8268, 5.7612], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-7, group: 1, location: [24.2388, 11.1732], radius: 1, coupling: 2, reward: 3, repeat: false}
rovers:
  - {start: [15, 14.5], max_step: 1, observation_radius: 5}
  - {start: [15, 15.5], max_step: 1, observation_radius: 5}
objectives:
  - {name: first-half, steps: first-half}   # steps 0..11, every POI
  - {name: whole-episode, steps: all}
