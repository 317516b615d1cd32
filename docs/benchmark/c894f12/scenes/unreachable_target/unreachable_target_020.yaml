name: unreachable_target_020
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4458, -0.4615]
  yaw: -2.7242
  role: pick
- name: c1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.8054, 0.6306]
  yaw: -1.5776
  role: clutter
- name: c2
  model: ycb/wood_block
  on: place_table
  xy: [0.9247, 0.4067]
  yaw: -1.9376
  role: clutter
- name: c3
  model: ycb/sugar_box
  on: place_table
  xy: [0.6927, 0.3933]
  yaw: -1.2507
  role: clutter
- name: c4
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.8437, 0.2623]
  yaw: 0.7583
  role: clutter
- name: c5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.4576, 0.4948]
  yaw: 1.1693
  role: clutter
- name: c6
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6239, 0.6608]
  yaw: -1.6826
  role: clutter
- name: c7
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4111, 0.6643]
  yaw: -1.5243
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 20
