name: unreachable_target_018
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3984, -0.2912]
  yaw: -0.4862
  role: pick
- name: c1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7852, 0.3824]
  yaw: -2.3281
  role: clutter
- name: c2
  model: ycb/gelatin_box
  on: place_table
  xy: [1.0103, 0.2569]
  yaw: -2.4509
  role: clutter
- name: c3
  model: ycb/cracker_box
  on: place_table
  xy: [0.5708, 0.4399]
  yaw: -1.7056
  role: clutter
- name: c4
  model: ycb/coffee_can
  on: place_table
  xy: [0.4906, 0.6553]
  yaw: -2.9832
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 18
