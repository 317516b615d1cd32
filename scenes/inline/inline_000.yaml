name: inline_000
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
  xy: [0.659, -0.2873]
  yaw: 0.8644
  role: pick
- name: cup2
  model: ycb/cup_medium
  on: pick_table
  xy: [0.4471, -0.467]
  yaw: 0.9447
  role: pick
- name: cup3
  model: ycb/cup_large
  on: pick_table
  xy: [0.3559, -0.623]
  yaw: -0.5991
  role: pick
- name: cup4
  model: ycb/tumbler
  on: pick_table
  xy: [0.4806, -0.3137]
  yaw: -1.5388
  role: pick
task:
  cost: inline
  alpha: 2500.0
  region: place_table
  sequence: [cup4, cup2, cup3, cup1]
  line:
    point: [0.4743, 0.27]
    angle: 1.6176
cameras: default
index: 0
