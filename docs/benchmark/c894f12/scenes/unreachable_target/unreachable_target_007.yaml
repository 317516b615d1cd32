name: unreachable_target_007
suite: unreachable_target
seed: 2024
level: 5
tables:
- name: pick_table
  center: [0.55, -0.45]
  size: [0.6, 0.5]
  top_z: 0.0
- name: place_table
  center: [0.7, 0.45]
  size: [0.8, 0.6]
  top_z: 0.0
objects:
- name: pick
  model: ycb/chips_can
  on: pick_table
  xy: [0.5791, -0.2703]
  yaw: -0.0349
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6109, 0.6641]
  yaw: 0.8886
  role: clutter
- name: c2
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8086, 0.5622]
  yaw: 2.5999
  role: clutter
- name: c3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6442, 0.4649]
  yaw: 2.133
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.9798, 0.3691]
  yaw: -2.8302
  role: clutter
- name: c5
  model: ycb/coffee_can
  on: place_table
  xy: [0.8111, 0.2294]
  yaw: -1.3948
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 7
