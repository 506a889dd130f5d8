# docs/tutorials/add-a-problem.md: a new rover scenario. A wall splits the map; the team can
# earn a little at once on its own side (home, one rover suffices) or walk around the wall's
# end to a rich POI that needs both rovers together (across). The trade-off is shown by
# scripted strategies in docs/examples/add_a_problem.cpp.
# [tutorial:scenario]
format: moshape-rover
name: detour
world: {size: [16, 16]}
episode: {steps: 30}
walls:
  - [[0, 8], [12, 8]]          # the gap is x > 12
pois:
  - {name: home, group: 0, location: [3, 3], radius: 1.5, coupling: 1, reward: 1}
  - {name: across, group: 1, location: [3, 13], radius: 1.5, coupling: 2, reward: 4}
rovers:
  - {start: [3, 6], max_step: 1, observation_radius: 5}
  - {start: [4, 6], max_step: 1, observation_radius: 5}
objectives:
  - {name: home, groups: [0]}
  - {name: across, groups: [1]}
# [tutorial:scenario]
