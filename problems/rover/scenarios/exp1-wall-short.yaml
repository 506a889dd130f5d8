# Difficulty sweep of Experiment 1 (studies/specs/science/wall-sweep.yaml), the easy end:
# exp1-wall.yaml with a wall of length 8 (x = 10 from y = 6 to 14, gaps of 6 at the top and the
# bottom) instead of 16; everything else as there (near POIs 1 point per step, far POIs behind
# the wall 5 per step, coupling 2, sensors of radius 5 that cannot see the far POIs from the
# start). A scripted team going around the wall earns 70 at a far POI (the paper's wall: 40)
# against 23 for staying near, so the local optimum of staying near pulls least: tests whether
# plain NSGA-II escapes it when the detour is short. "Far" POIs (for the escape rate) are those
# whose name starts with "far".
# Trade-offs proven by scripted teams in tests/rover/test_rover_tradeoffs.cpp (WallSweep).
format: moshape-rover
name: exp1-wall-short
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
  - [[10, 6], [10, 14]]   # gaps of 6 at the top and the bottom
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
