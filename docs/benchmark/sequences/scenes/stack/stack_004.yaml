name: stack_004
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
  xy: [0.5791, -0.3085]
  yaw: 2.7798
  role: pick
- name: block2
  model: ycb/block_brick
  on: pick_table
  xy: [0.3353, -0.4855]
  yaw: 2.3128
  role: pick
- name: block3
  model: ycb/block_cube
  on: pick_table
  xy: [0.3926, -0.3345]
  yaw: 1.5369
  role: pick
- name: block4
  model: ycb/block_cube_small
  on: pick_table
  xy: [0.5136, -0.4683]
  yaw: 1.9281
  role: pick
- name: block5
  model: ycb/block_tall
  on: pick_table
  xy: [0.3149, -0.6463]
  yaw: -0.2567
  role: pick
task:
  cost: stack
  alpha: 1.0
  region: place_table
  bounds: [0.3776, 0.5776, 0.2126, 0.4126]
  sequence: [block1, block2, block3, block4, block5]
  stack:
    xy: [0.4776, 0.3126]
cameras: default
index: 4
