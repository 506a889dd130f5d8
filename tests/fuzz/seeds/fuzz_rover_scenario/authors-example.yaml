Meta:
  num_objs: 2
Environment:
  dimensions: [20, 20]
  ep_length: 25
  timestep_penalty: 0
  global_reward_mode: "Aggregated"
  observation_mode: 'density'
  poi_obs_temp: 2
  agent_obs_temp: 2
  include_location_in_obs: False
  pois:
    - obj: 0
      location: [4, 6]
      radius: 1
      coupling: 2
      obs_window: [0, 100]
      reward: 1
      repeat: True
    - obj: 1
      location: [15, 16]
      radius: 2
      coupling: 1
      obs_window: [3, 10]
      reward: 5
      repeat: False
Agents:
  starting_locs: [[3, 3], [3, 4]]
  num_sensors: [4, 4]
  observation_radii: [5, 5]
  max_step_sizes: [1, 1]
