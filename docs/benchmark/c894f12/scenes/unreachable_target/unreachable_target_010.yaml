name: unreachable_target_010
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3294, -0.4554]
  yaw: -2.6182
  role: pick
- name: c1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.728, 0.6705]
  yaw: 3.1117
  role: clutter
- name: c2
  model: ycb/mug
  on: place_table
  xy: [0.4887, 0.5136]
  yaw: 1.2703
  role: clutter
- name: c3
  model: ycb/softball
  on: place_table
  xy: [0.7675, 0.4693]
  yaw: 1.7051
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6748, 0.2817]
  yaw: -2.3275
  role: clutter
- name: c5
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8801, 0.3154]
  yaw: -0.7169
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 10
