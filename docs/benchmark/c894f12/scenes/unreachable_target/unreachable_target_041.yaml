name: unreachable_target_041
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3861, -0.5087]
  yaw: 2.6612
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.9323, 0.4237]
  yaw: 2.3165
  role: clutter
- name: c2
  model: ycb/wood_block
  on: place_table
  xy: [0.8259, 0.2657]
  yaw: -1.1649
  role: clutter
- name: c3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5511, 0.3973]
  yaw: -0.8974
  role: clutter
- name: c4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.703, 0.5821]
  yaw: 0.22
  role: clutter
- name: c5
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.518, 0.6451]
  yaw: -3.0568
  role: clutter
- name: c6
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6297, 0.234]
  yaw: 2.5982
  role: clutter
- name: c7
  model: ycb/tumbler
  on: place_table
  xy: [1.0136, 0.2212]
  yaw: 0.0919
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 41
