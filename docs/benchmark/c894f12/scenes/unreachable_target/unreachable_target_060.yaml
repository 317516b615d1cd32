name: unreachable_target_060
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4762, -0.38]
  yaw: 2.4727
  role: pick
- name: c1
  model: ycb/coffee_can
  on: place_table
  xy: [0.6732, 0.6257]
  yaw: -0.87
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.4222, 0.5459]
  yaw: -2.8697
  role: clutter
- name: c3
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6408, 0.3453]
  yaw: 0.725
  role: clutter
- name: c4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.8813, 0.4539]
  yaw: -0.9259
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 60
