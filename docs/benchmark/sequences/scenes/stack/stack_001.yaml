name: stack_001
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
  xy: [0.5259, -0.346]
  yaw: 1.2657
  role: pick
- name: block2
  model: ycb/block_brick
  on: pick_table
  xy: [0.3258, -0.3029]
  yaw: 2.8128
  role: pick
- name: block3
  model: ycb/block_cube
  on: pick_table
  xy: [0.3747, -0.6035]
  yaw: -1.2931
  role: pick
- name: block4
  model: ycb/block_cube_small
  on: pick_table
  xy: [0.465, -0.4863]
  yaw: 0.3694
  role: pick
- name: block5
  model: ycb/block_tall
  on: pick_table
  xy: [0.3074, -0.4441]
  yaw: -0.1373
  role: pick
task:
  cost: stack
  alpha: 1.0
  region: place_table
  bounds: [0.3144, 0.5144, 0.2724, 0.4724]
  sequence: [block1, block2, block3, block4, block5]
  stack:
    xy: [0.4144, 0.3724]
cameras: default
index: 1
