name: unreachable_target_049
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.359, -0.5329]
  yaw: 2.1341
  role: pick
- name: c1
  model: ycb/sugar_box
  on: place_table
  xy: [0.8971, 0.4761]
  yaw: 2.9854
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.7012, 0.4216]
  yaw: -2.6269
  role: clutter
- name: c3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6227, 0.655]
  yaw: 0.9524
  role: clutter
- name: c4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6384, 0.2239]
  yaw: 1.678
  role: clutter
- name: c5
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.9296, 0.2481]
  yaw: 0.83
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 49
