name: unreachable_target_002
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3448, -0.4369]
  yaw: -1.1849
  role: pick
- name: c1
  model: ycb/wood_block
  on: place_table
  xy: [0.6956, 0.5028]
  yaw: 0.4116
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.4841, 0.6698]
  yaw: -1.9454
  role: clutter
- name: c3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7805, 0.3153]
  yaw: -2.7521
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.6226, 0.2461]
  yaw: -0.3231
  role: clutter
- name: c5
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8939, 0.4697]
  yaw: -0.6431
  role: clutter
- name: c6
  model: ycb/coffee_can
  on: place_table
  xy: [0.489, 0.4688]
  yaw: 0.7036
  role: clutter
- name: c7
  model: ycb/softball
  on: place_table
  xy: [0.9707, 0.2534]
  yaw: -2.5397
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 2
