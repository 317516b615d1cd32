name: unreachable_target_035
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3928, -0.2659]
  yaw: 0.1644
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8628, 0.3882]
  yaw: -3.0642
  role: clutter
- name: c2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7493, 0.642]
  yaw: -2.2688
  role: clutter
- name: c3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6502, 0.3763]
  yaw: 1.3933
  role: clutter
- name: c4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.4959, 0.46]
  yaw: 1.5172
  role: clutter
- name: c5
  model: ycb/pudding_box
  on: place_table
  xy: [0.5337, 0.649]
  yaw: 2.0577
  role: clutter
- name: c6
  model: ycb/soup_can
  on: place_table
  xy: [0.992, 0.2433]
  yaw: 1.6719
  role: clutter
- name: c7
  model: ycb/chips_can
  on: place_table
  xy: [0.7207, 0.2181]
  yaw: 2.7866
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 35
