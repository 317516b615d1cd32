name: inline_003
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
  xy: [0.3549, -0.6038]
  yaw: -0.6488
  role: pick
- name: cup2
  model: ycb/cup_medium
  on: pick_table
  xy: [0.5477, -0.447]
  yaw: -0.7
  role: pick
- name: cup3
  model: ycb/cup_large
  on: pick_table
  xy: [0.369, -0.3492]
  yaw: 1.3144
  role: pick
- name: cup4
  model: ycb/tumbler
  on: pick_table
  xy: [0.605, -0.2631]
  yaw: -0.1071
  role: pick
task:
  cost: inline
  alpha: 2500.0
  region: place_table
  sequence: [cup4, cup2, cup3, cup1]
  line:
    point: [0.4842, 0.27]
    angle: 1.6611
cameras: default
index: 3
