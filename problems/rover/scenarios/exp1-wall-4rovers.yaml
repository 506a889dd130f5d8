# Team size (issue 12, question 3; studies/specs/science/team-size.yaml): Experiment 1 of the
# paper (exp1-wall.yaml) with 4 rovers instead of 2. Same world, wall (x = 10, y 2..18), POIs,
# rewards and objectives; the rovers start on a short symmetric line between the two near POIs
# (x = 5, y = 8.5, 9.5, 10.5, 11.5; the original: 9.5, 10.5) and every POI needs the whole team
# (coupling 4 instead of 2), so the trade-off stays: the team has to choose one near POI
# (1 point per step, a split team earns nothing), and going around the wall to the far POI
# of the same objective (5 per step) beats staying near, at the cost of the early reward
# (scripted teams: 22 staying near, 35 going around, unpaid for 18 of the 25 steps); the
# straight route is blocked. Tests whether the effect of shaping grows or shrinks
# with the joint state's dimension (the behaviour matrix is 25 x 8). "Far" POIs (for the
# escape rate) are those whose name starts with "far".
# Trade-offs proven by scripted teams in tests/rover/test_rover_tradeoffs.cpp (WallSweep).
format: moshape-rover
name: exp1-wall-4rovers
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
  - [[10, 2], [10, 18]]   # gaps of 2 at the top and the bottom
pois:
  - {name: near-a, group: 0, location: [3, 12.5], radius: 1, coupling: 4, reward: 1}
  - {name: near-b, group: 1, location: [3, 7.5], radius: 1, coupling: 4, reward: 1}
  - {name: far-a, group: 0, location: [15, 12.5], radius: 1, coupling: 4, reward: 5}
  - {name: far-b, group: 1, location: [15, 7.5], radius: 1, coupling: 4, reward: 5}
rovers:
  - {start: [5, 8.5], max_step: 1, observation_radius: 5}
  - {start: [5, 9.5], max_step: 1, observation_radius: 5}
  - {start: [5, 10.5], max_step: 1, observation_radius: 5}
  - {start: [5, 11.5], max_step: 1, observation_radius: 5}
objectives:
  - {name: reward-a, groups: [0]}
  - {name: reward-b, groups: [1]}
