name: unreachable_target_098
suite: unreachable_target
seed: 2024
level: 7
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
  xy: [0.3529, -0.2899]
  yaw: 0.5425
  role: pick
- name: c1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7832, 0.4851]
  yaw: -2.8104
  role: clutter
- name: c2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5022, 0.5314]
  yaw: 2.032
  role: clutter
- name: c3
  model: ycb/cracker_box
  on: place_table
  xy: [0.713, 0.2801]
  yaw: -2.932
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.9327, 0.2869]
  yaw: 1.9658
  role: clutter
- name: c5
  model: ycb/coffee_can
  on: place_table
  xy: [0.6348, 0.6776]
  yaw: 0.8289
  role: clutter
- name: c6
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.4132, 0.6688]
  yaw: 1.9154
  role: clutter
- name: c7
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5363, 0.3811]
  yaw: -1.2924
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 98
