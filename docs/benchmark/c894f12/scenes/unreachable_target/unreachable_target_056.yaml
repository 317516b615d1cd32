name: unreachable_target_056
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.507, -0.2543]
  yaw: -0.5065
  role: pick
- name: c1
  model: ycb/coffee_can
  on: place_table
  xy: [0.7641, 0.481]
  yaw: 3.0097
  role: clutter
- name: c2
  model: ycb/pudding_box
  on: place_table
  xy: [0.5575, 0.6172]
  yaw: 2.2309
  role: clutter
- name: c3
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8446, 0.2572]
  yaw: 3.0528
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.5339, 0.4036]
  yaw: 2.3983
  role: clutter
- name: c5
  model: ycb/tumbler
  on: place_table
  xy: [0.3775, 0.5876]
  yaw: 1.6587
  role: clutter
- name: c6
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.9779, 0.3427]
  yaw: -2.6293
  role: clutter
- name: c7
  model: ycb/sugar_box
  on: place_table
  xy: [0.6637, 0.2454]
  yaw: -2.6197
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 56
