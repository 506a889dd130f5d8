# Experiment 1 of the paper: obstacle navigation. Two rovers start between two low-value POIs
# (one per objective, 1 point per step while both rovers are within 1 of it): the team has to
# choose one. An identical pair worth 5 points per step lies behind a wall; reaching it costs the
# early reward, and the rovers' sensors (radius 5) cannot see it from the start.
format: moshape-rover
name: exp1-wall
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
