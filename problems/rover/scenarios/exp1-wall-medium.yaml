# Difficulty sweep of Experiment 1 (studies/specs/science/wall-sweep.yaml), between the easy
# end and the paper's setting: exp1-wall.yaml with a wall of length 12 (x = 10 from y = 4 to 16,
# gaps of 4 at the top and the bottom) instead of 16; everything else as there. A scripted team
# going around the wall earns 55 at a far POI against 23 for staying near (gaps of 6: 70; the
# paper's gaps of 2: 40). "Far" POIs (for the escape rate) are those whose name starts with "far".
# Trade-offs proven by scripted teams in tests/rover/test_rover_tradeoffs.cpp (WallSweep).
format: moshape-rover
name: exp1-wall-medium
world:
  size: [20, 20]
  moves: rescale          # each move has length exactly max_step, as in the authors' code
episode:
  steps: 25
sensors:
  mode: density
  poi_temperature: 2
  rover_temperature: 2
walls:
  - [[10, 4], [10, 16]]   # gaps of 4 at the top and the bottom
pois:
  - {name: near-a, group: 0, location: [3, 12.5], radius: 1, coupling: 2, reward: 1}
  - {name: near-b, group: 1, location: [3, 7.5], radius: 1, coupling: 2, reward: 1}
  - {name: far-a, group: 0, location: [15, 12.5], radius: 1, coupling: 2, reward: 5}
  - {name: far-b, group: 1, location: [15, 7.5], radius: 1, coupling: 2, reward: 5}
rovers:
  - {start: [5, 9.5], max_step: 1, observation_radius: 5}
  - {start: [5, 10.5], max_step: 1, observation_radius: 5}
objectives:
  - {name: reward-a, groups: [0]}
  - {name: reward-b, groups: [1]}
