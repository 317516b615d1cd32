name: stack_000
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
  xy: [0.3402, -0.5606]
  yaw: 1.7147
  role: pick
- name: block2
  model: ycb/block_brick
  on: pick_table
  xy: [0.5115, -0.4436]
  yaw: 0.7785
  role: pick
- name: block3
  model: ycb/block_cube
  on: pick_table
  xy: [0.3497, -0.3258]
  yaw: -1.5335
  role: pick
- name: block4
  model: ycb/block_cube_small
  on: pick_table
  xy: [0.4867, -0.2529]
  yaw: -2.9181
  role: pick
- name: block5
  model: ycb/block_tall
  on: pick_table
  xy: [0.6366, -0.3023]
  yaw: 0.4142
  role: pick
task:
  cost: stack
  alpha: 1.0
  region: place_table
  bounds: [0.3141, 0.5141, 0.3146, 0.5146]
  sequence: [block1, block2, block3, block4, block5]
  stack:
    xy: [0.4141, 0.4146]
cameras: default
index: 0
