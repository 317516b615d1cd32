name: unreachable_target_077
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3949, -0.3405]
  yaw: 3.0827
  role: pick
- name: c1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9553, 0.4199]
  yaw: -0.0402
  role: clutter
- name: c2
  model: ycb/softball
  on: place_table
  xy: [0.75, 0.3443]
  yaw: -2.3207
  role: clutter
- name: c3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5989, 0.5565]
  yaw: -0.7803
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.8034, 0.6585]
  yaw: 2.7787
  role: clutter
- name: c5
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.9233, 0.2191]
  yaw: 2.8659
  role: clutter
- name: c6
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.3843, 0.5769]
  yaw: -1.302
  role: clutter
- name: c7
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.668, 0.2056]
  yaw: 1.3427
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 77
