name: stack_003
suite: stack
seed: 2024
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
- name: block1
  model: ycb/block_cube_large
  on: pick_table
  xy: [0.3442, -0.4597]
  yaw: -2.8274
  role: pick
- name: block2
  model: ycb/block_brick
  on: pick_table
  xy: [0.4359, -0.2711]
  yaw: -0.1132
  role: pick
- name: block3
  model: ycb/block_cube
  on: pick_table
  xy: [0.5074, -0.4946]
  yaw: 0.3556
  role: pick
- name: block4
  model: ycb/block_cube_small
  on: pick_table
  xy: [0.5995, -0.3454]
  yaw: 1.295
  role: pick
- name: block5
  model: ycb/block_tall
  on: pick_table
  xy: [0.3783, -0.5954]
  yaw: 1.9475
  role: pick
task:
  cost: stack
  alpha: 1.0
  region: place_table
  bounds: [0.3653, 0.5653, 0.3051, 0.5051]
  sequence: [block1, block2, block3, block4, block5]
  stack:
    xy: [0.4653, 0.4051]
cameras: default
index: 3
