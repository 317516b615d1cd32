name: unreachable_target_068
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3722, -0.3674]
  yaw: 1.042
  role: pick
- name: c1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6369, 0.59]
  yaw: 1.4407
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6907, 0.4067]
  yaw: -1.8632
  role: clutter
- name: c3
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.8973, 0.4323]
  yaw: -2.1943
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4378, 0.487]
  yaw: 0.9194
  role: clutter
- name: c5
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5973, 0.2689]
  yaw: 1.0653
  role: clutter
- name: c6
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.7862, 0.6336]
  yaw: 0.0771
  role: clutter
- name: c7
  model: ycb/pudding_box
  on: place_table
  xy: [0.8276, 0.2769]
  yaw: -1.7326
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 68
