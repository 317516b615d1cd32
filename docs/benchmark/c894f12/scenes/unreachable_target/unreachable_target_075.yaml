name: unreachable_target_075
suite: unreachable_target
seed: 2024
level: 4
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.386, -0.4329]
  yaw: -3.1234
  role: pick
- name: c1
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6912, 0.5104]
  yaw: -2.2989
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6331, 0.2695]
  yaw: 3.0167
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.9061, 0.4296]
  yaw: -1.3132
  role: clutter
- name: c4
  model: ycb/coffee_can
  on: place_table
  xy: [0.7933, 0.674]
  yaw: 3.1213
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 75
