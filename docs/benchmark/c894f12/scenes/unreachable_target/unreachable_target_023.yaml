name: unreachable_target_023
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.356, -0.4886]
  yaw: 0.7887
  role: pick
- name: c1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7144, 0.5015]
  yaw: 1.3464
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.6616, 0.2953]
  yaw: 3.0779
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.9164, 0.4268]
  yaw: 0.3255
  role: clutter
- name: c4
  model: ycb/mug
  on: place_table
  xy: [0.5077, 0.477]
  yaw: -1.0706
  role: clutter
- name: c5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.715, 0.6833]
  yaw: -1.5782
  role: clutter
- name: c6
  model: ycb/tumbler
  on: place_table
  xy: [0.5518, 0.6782]
  yaw: -0.8813
  role: clutter
- name: c7
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.9494, 0.2494]
  yaw: -1.6306
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 23
