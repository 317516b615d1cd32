name: unreachable_target_051
suite: unreachable_target
seed: 2024
level: 4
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
- name: pick
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.3803, -0.3839]
  yaw: 2.582
  role: pick
- name: c1
  model: ycb/wood_block
  on: place_table
  xy: [0.7129, 0.6619]
  yaw: -3.0954
  role: clutter
- name: c2
  model: ycb/sugar_box
  on: place_table
  xy: [0.5164, 0.4816]
  yaw: 0.0112
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.4381, 0.6831]
  yaw: 0.305
  role: clutter
- name: c4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8902, 0.4374]
  yaw: -2.6578
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 51
