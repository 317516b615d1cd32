name: unreachable_target_076
suite: unreachable_target
seed: 2024
level: 5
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4869, -0.3719]
  yaw: 1.5479
  role: pick
- name: c1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.9306, 0.4152]
  yaw: 1.7448
  role: clutter
- name: c2
  model: ycb/chips_can
  on: place_table
  xy: [0.7517, 0.4385]
  yaw: 2.1533
  role: clutter
- name: c3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.7616, 0.2681]
  yaw: -2.7596
  role: clutter
- name: c4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5607, 0.4095]
  yaw: -0.4494
  role: clutter
- name: c5
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.3959, 0.5881]
  yaw: -2.449
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 76
