# Experiment 2 of the paper: the temporal trade-off. Both rovers start at the centre. An inner
# ring of 1-point POIs that one rover activates alone; an outer ring of 3-point POIs that need
# both rovers together; every POI pays once. Objective 1 is the reward of the first half of the
# episode (steps 0-10), objective 2 the reward of the whole episode (steps 0-21). The outer ring
# is too far to reach in the first half, and 22 steps are far too few to collect everything.
format: moshape-rover
name: exp2-temporal
world:
  size: [30, 30]
episode:
  steps: 22
sensors:
  mode: density
  poi_temperature: 2
  rover_temperature: 2
pois:
  - {name: inner-0, group: 0, location: [18.5000, 15.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-1, group: 0, location: [15.0000, 18.5000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-2, group: 0, location: [11.5000, 15.0000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: inner-3, group: 0, location: [15.0000, 11.5000], radius: 1, coupling: 1, reward: 1, repeat: false}
  - {name: outer-0, group: 1, location: [28.0000, 15.0000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-1, group: 1, location: [27.5570, 18.3646], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-2, group: 1, location: [26.2583, 21.5000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-3, group: 1, location: [24.1924, 24.1924], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-4, group: 1, location: [21.5000, 26.2583], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-5, group: 1, location: [18.3646, 27.5570], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-6, group: 1, location: [15.0000, 28.0000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-7, group: 1, location: [11.6354, 27.5570], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-8, group: 1, location: [8.5000, 26.2583], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-9, group: 1, location: [5.8076, 24.1924], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-10, group: 1, location: [3.7417, 21.5000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-11, group: 1, location: [2.4430, 18.3646], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-12, group: 1, location: [2.0000, 15.0000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-13, group: 1, location: [2.4430, 11.6354], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-14, group: 1, location: [3.7417, 8.5000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-15, group: 1, location: [5.8076, 5.8076], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-16, group: 1, location: [8.5000, 3.7417], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-17, group: 1, location: [11.6354, 2.4430], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-18, group: 1, location: [15.0000, 2.0000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-19, group: 1, location: [18.3646, 2.4430], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-20, group: 1, location: [21.5000, 3.7417], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-21, group: 1, location: [24.1924, 5.8076], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-22, group: 1, location: [26.2583, 8.5000], radius: 1, coupling: 2, reward: 3, repeat: false}
  - {name: outer-23, group: 1, location: [27.5570, 11.6354], radius: 1, coupling: 2, reward: 3, repeat: false}
rovers:
  - {start: [15, 14.5], max_step: 1, observation_radius: 5}
  - {start: [15, 15.5], max_step: 1, observation_radius: 5}
objectives:
  - {name: first-half, steps: first-half}   # steps 0..10, every POI
  - {name: whole-episode, steps: all}
