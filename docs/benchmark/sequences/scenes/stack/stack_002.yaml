name: stack_002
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
  xy: [0.4235, -0.5108]
  yaw: 0.0264
  role: pick
- name: block2
  model: ycb/block_brick
  on: pick_table
  xy: [0.5735, -0.3869]
  yaw: -0.0902
  role: pick
- name: block3
  model: ycb/block_cube
  on: pick_table
  xy: [0.3113, -0.3918]
  yaw: -2.4869
  role: pick
- name: block4
  model: ycb/block_cube_small
  on: pick_table
  xy: [0.3098, -0.6345]
  yaw: -3.122
  role: pick
- name: block5
  model: ycb/block_tall
  on: pick_table
  xy: [0.4047, -0.2718]
  yaw: -1.9454
  role: pick
task:
  cost: stack
  alpha: 1.0
  region: place_table
  bounds: [0.3462, 0.5462, 0.3367, 0.5367]
  sequence: [block1, block2, block3, block4, block5]
  stack:
    xy: [0.4462, 0.4367]
cameras: default
index: 2
