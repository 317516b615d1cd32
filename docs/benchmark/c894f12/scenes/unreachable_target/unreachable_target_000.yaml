name: unreachable_target_000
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5423, -0.2763]
  yaw: 0.2752
  role: pick
- name: c1
  model: ycb/wood_block
  on: place_table
  xy: [0.8225, 0.5593]
  yaw: 1.6047
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.9439, 0.3598]
  yaw: 1.9865
  role: clutter
- name: c3
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6288, 0.6323]
  yaw: 0.2364
  role: clutter
- name: c4
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4039, 0.6457]
  yaw: 2.5062
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 0
