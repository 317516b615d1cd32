name: unreachable_target_014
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.3375, -0.5431]
  yaw: -3.0124
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.7561, 0.4061]
  yaw: 1.7088
  role: clutter
- name: c2
  model: ycb/sugar_box
  on: place_table
  xy: [0.8845, 0.2357]
  yaw: 0.2755
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.929, 0.4726]
  yaw: 1.345
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.5694, 0.4497]
  yaw: -1.1419
  role: clutter
- name: c5
  model: ycb/pitcher
  on: place_table
  xy: [0.6203, 0.6451]
  yaw: -0.0345
  role: clutter
- name: c6
  model: ycb/tumbler
  on: place_table
  xy: [0.4159, 0.5988]
  yaw: -1.7782
  role: clutter
- name: c7
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6325, 0.257]
  yaw: -0.9007
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 14
