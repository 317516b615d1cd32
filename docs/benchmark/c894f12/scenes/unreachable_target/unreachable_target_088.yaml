name: unreachable_target_088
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
  model: ycb/mug
  on: pick_table
  xy: [0.3487, -0.4497]
  yaw: 0.1641
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8434, 0.4441]
  yaw: 2.4118
  role: clutter
- name: c2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6255, 0.4337]
  yaw: 2.3189
  role: clutter
- name: c3
  model: ycb/sugar_box
  on: place_table
  xy: [0.7804, 0.6608]
  yaw: 0.892
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.9751, 0.2709]
  yaw: -2.0383
  role: clutter
- name: c5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5, 0.5629]
  yaw: 2.2698
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 88
