name: unreachable_target_005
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3684, -0.2758]
  yaw: -0.5578
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7118, 0.4906]
  yaw: -2.135
  role: clutter
- name: c2
  model: ycb/wood_block
  on: place_table
  xy: [0.8216, 0.2592]
  yaw: 1.7294
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6012, 0.318]
  yaw: -2.7333
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.4931, 0.5295]
  yaw: -0.5035
  role: clutter
- name: c5
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8053, 0.6628]
  yaw: -1.7417
  role: clutter
- name: c6
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.9999, 0.2645]
  yaw: 1.5167
  role: clutter
- name: c7
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5945, 0.6596]
  yaw: 1.2902
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 5
