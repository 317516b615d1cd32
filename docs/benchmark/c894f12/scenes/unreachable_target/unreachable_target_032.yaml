name: unreachable_target_032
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4364, -0.3255]
  yaw: 2.5019
  role: pick
- name: c1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.6649, 0.6535]
  yaw: 1.5613
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4116, 0.636]
  yaw: 0.766
  role: clutter
- name: c3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.7372, 0.4918]
  yaw: 0.4704
  role: clutter
- name: c4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5628, 0.4539]
  yaw: 0.503
  role: clutter
- name: c5
  model: ycb/soup_can
  on: place_table
  xy: [0.9603, 0.3865]
  yaw: 0.2341
  role: clutter
- name: c6
  model: ycb/tumbler
  on: place_table
  xy: [0.6525, 0.304]
  yaw: -2.0583
  role: clutter
- name: c7
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.7982, 0.225]
  yaw: -1.8668
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 32
