name: inline_001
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
  xy: [0.4949, -0.4384]
  yaw: -1.496
  role: pick
- name: cup2
  model: ycb/cup_medium
  on: pick_table
  xy: [0.3508, -0.3588]
  yaw: -2.1177
  role: pick
- name: cup3
  model: ycb/cup_large
  on: pick_table
  xy: [0.6195, -0.2695]
  yaw: -2.456
  role: pick
- name: cup4
  model: ycb/tumbler
  on: pick_table
  xy: [0.319, -0.5499]
  yaw: 2.141
  role: pick
task:
  cost: inline
  alpha: 2500.0
  region: place_table
  sequence: [cup2, cup4, cup3, cup1]
  line:
    point: [0.553, 0.27]
    angle: 1.6852
cameras: default
index: 1
