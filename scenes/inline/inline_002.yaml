name: inline_002
suite: inline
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
- name: cup1
  model: ycb/cup_small
  on: pick_table
  xy: [0.4781, -0.4017]
  yaw: -2.0948
  role: pick
- name: cup2
  model: ycb/cup_medium
  on: pick_table
  xy: [0.5819, -0.2831]
  yaw: 2.2127
  role: pick
- name: cup3
  model: ycb/cup_large
  on: pick_table
  xy: [0.334, -0.5859]
  yaw: 0.523
  role: pick
- name: cup4
  model: ycb/tumbler
  on: pick_table
  xy: [0.3289, -0.2832]
  yaw: 0.5998
  role: pick
task:
  cost: inline
  alpha: 2500.0
  region: place_table
  sequence: [cup1, cup3, cup2, cup4]
  line:
    point: [0.4572, 0.27]
    angle: 1.681
cameras: default
index: 2
