name: unreachable_target_026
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4025, -0.3013]
  yaw: -0.7937
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8375, 0.4765]
  yaw: 0.8392
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.5605, 0.5204]
  yaw: -1.9186
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.6136, 0.6764]
  yaw: 2.0061
  role: clutter
- name: c4
  model: ycb/mug
  on: place_table
  xy: [0.8485, 0.2529]
  yaw: -1.2269
  role: clutter
- name: c5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6226, 0.358]
  yaw: -1.6243
  role: clutter
- name: c6
  model: ycb/coffee_can
  on: place_table
  xy: [0.4156, 0.6102]
  yaw: -0.051
  role: clutter
- name: c7
  model: ycb/sugar_box
  on: place_table
  xy: [0.9979, 0.3018]
  yaw: 2.2731
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 26
