name: inline_004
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
  xy: [0.497, -0.4758]
  yaw: -2.2408
  role: pick
- name: cup2
  model: ycb/cup_medium
  on: pick_table
  xy: [0.522, -0.2636]
  yaw: -1.2294
  role: pick
- name: cup3
  model: ycb/cup_large
  on: pick_table
  xy: [0.3326, -0.4371]
  yaw: 2.6667
  role: pick
- name: cup4
  model: ycb/tumbler
  on: pick_table
  xy: [0.3165, -0.6012]
  yaw: 2.6844
  role: pick
task:
  cost: inline
  alpha: 2500.0
  region: place_table
  sequence: [cup2, cup4, cup3, cup1]
  line:
    point: [0.5791, 0.27]
    angle: 1.6854
cameras: default
index: 4
