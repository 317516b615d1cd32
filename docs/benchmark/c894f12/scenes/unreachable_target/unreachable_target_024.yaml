name: unreachable_target_024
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3732, -0.4956]
  yaw: 1.48
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.722, 0.5648]
  yaw: 1.1741
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.498, 0.5977]
  yaw: -1.8634
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.5803, 0.4365]
  yaw: 2.1238
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.7799, 0.2932]
  yaw: 2.198
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 24
