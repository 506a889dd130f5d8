# Team size (issue 12, question 3; studies/specs/science/team-size.yaml): Experiment 2 of the
# paper (exp2-temporal.yaml) with 4 rovers instead of 2. Same world, rings, rewards, one-time
# POIs and objectives (reward of steps 0-10, reward of the whole episode, steps 0-21); the
# rovers start around the centre, 0.5 from it on the four axes (the original: (15, 14.5) and
# (15, 15.5)). The inner ring (1 point) is still activated by one rover alone (coupling 1); the
# outer ring (3 points) needs the whole team (coupling 4 instead of 2), as in the original
# where it needs both rovers. Keeping coupling 2 would let a 3- or 4-rover team split, part
# rushing the inner ring while a pair sweeps the outer one, which weakens the trade-off; with
# the whole team needed, every rover sent to the inner ring delays the outer ring for all, so
# the trade-off stays: rushing the inner ring wins the first half (scripted: 4 and 7 for the
# whole episode), the team sweeping the outer ring the whole episode (1 and 10), and the outer
# ring cannot be reached in the first half. Tests whether the effect of shaping grows or
# shrinks with the joint state's dimension (the behaviour matrix is 22 x 8).
# Trade-offs proven by scripted teams in tests/rover/test_rover_tradeoffs.cpp (TeamSize/Exp2).
format: moshape-rover
name: exp2-temporal-4rovers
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
  - {name: outer-0, group: 1, location: [28.0000, 15.0000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-1, group: 1, location: [27.5570, 18.3646], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-2, group: 1, location: [26.2583, 21.5000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-3, group: 1, location: [24.1924, 24.1924], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-4, group: 1, location: [21.5000, 26.2583], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-5, group: 1, location: [18.3646, 27.5570], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-6, group: 1, location: [15.0000, 28.0000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-7, group: 1, location: [11.6354, 27.5570], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-8, group: 1, location: [8.5000, 26.2583], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-9, group: 1, location: [5.8076, 24.1924], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-10, group: 1, location: [3.7417, 21.5000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-11, group: 1, location: [2.4430, 18.3646], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-12, group: 1, location: [2.0000, 15.0000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-13, group: 1, location: [2.4430, 11.6354], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-14, group: 1, location: [3.7417, 8.5000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-15, group: 1, location: [5.8076, 5.8076], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-16, group: 1, location: [8.5000, 3.7417], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-17, group: 1, location: [11.6354, 2.4430], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-18, group: 1, location: [15.0000, 2.0000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-19, group: 1, location: [18.3646, 2.4430], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-20, group: 1, location: [21.5000, 3.7417], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-21, group: 1, location: [24.1924, 5.8076], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-22, group: 1, location: [26.2583, 8.5000], radius: 1, coupling: 4, reward: 3, repeat: false}
  - {name: outer-23, group: 1, location: [27.5570, 11.6354], radius: 1, coupling: 4, reward: 3, repeat: false}
rovers:
  - {start: [15, 14.5], max_step: 1, observation_radius: 5}
  - {start: [15, 15.5], max_step: 1, observation_radius: 5}
  - {start: [14.5, 15], max_step: 1, observation_radius: 5}
  - {start: [15.5, 15], max_step: 1, observation_radius: 5}
objectives:
  - {name: first-half, steps: first-half}   # steps 0..10, every POI
  - {name: whole-episode, steps: all}
