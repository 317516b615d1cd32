name: unreachable_target_080
suite: unreachable_target
seed: 2024
level: 7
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.514, -0.3015]
  yaw: -0.7874
  role: pick
- name: c1
  model: ycb/pitcher
  on: place_table
  xy: [0.6942, 0.5679]
  yaw: 0.9566
  role: clutter
- name: c2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.5805, 0.3835]
  yaw: 2.6908
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.7491, 0.2458]
  yaw: -1.3608
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.9346, 0.4171]
  yaw: 1.9993
  role: clutter
- name: c5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4167, 0.5008]
  yaw: 1.4551
  role: clutter
- name: c6
  model: ycb/pudding_box
  on: place_table
  xy: [1.0205, 0.2389]
  yaw: 2.5283
  role: clutter
- name: c7
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5182, 0.653]
  yaw: -2.3642
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 80
