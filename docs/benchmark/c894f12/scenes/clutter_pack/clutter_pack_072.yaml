name: clutter_pack_072
suite: clutter_pack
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3907, -0.4314]
  yaw: -1.7446
  role: pick
- name: n1
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5397, -0.4317]
  yaw: -0.0815
  role: clutter
- name: n2
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4506, -0.5688]
  yaw: -3.0462
  role: clutter
- name: n3
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.3263, -0.5933]
  yaw: 2.6665
  role: clutter
- name: n4
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3305, -0.2893]
  yaw: -3.0853
  role: clutter
- name: n5
  model: ycb/cracker_box
  on: pick_table
  xy: [0.531, -0.3141]
  yaw: 0.3687
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5207, 0.3517]
  yaw: 1.6317
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.6245, 0.4157]
  yaw: -3.1025
  role: clutter
- name: p3
  model: ycb/pudding_box
  on: place_table
  xy: [0.6107, 0.5132]
  yaw: 0.2176
  role: clutter
- name: p4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6399, 0.2805]
  yaw: 2.6858
  role: clutter
- name: p5
  model: ycb/tumbler
  on: place_table
  xy: [0.735, 0.4856]
  yaw: -1.0318
  role: clutter
- name: p6
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6635, 0.6344]
  yaw: -0.7956
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.971, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 72
