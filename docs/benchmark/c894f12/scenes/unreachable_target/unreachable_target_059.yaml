name: unreachable_target_059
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
  model: ycb/mug
  on: pick_table
  xy: [0.3243, -0.4672]
  yaw: 1.7673
  role: pick
- name: c1
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.8307, 0.3302]
  yaw: -0.4962
  role: clutter
- name: c2
  model: ycb/tumbler
  on: place_table
  xy: [0.8559, 0.5764]
  yaw: 0.6774
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.6216, 0.6607]
  yaw: -2.7501
  role: clutter
- name: c4
  model: ycb/cracker_box
  on: place_table
  xy: [0.5592, 0.4628]
  yaw: -3.077
  role: clutter
- name: c5
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6475, 0.2741]
  yaw: 0.6499
  role: clutter
- name: c6
  model: ycb/bleach_cleanser
  on: place_table
  xy: [1.0257, 0.2106]
  yaw: -0.0286
  role: clutter
- name: c7
  model: ycb/chips_can
  on: place_table
  xy: [0.4473, 0.6274]
  yaw: -1.092
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 59
