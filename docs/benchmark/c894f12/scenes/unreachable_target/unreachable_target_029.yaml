name: unreachable_target_029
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
  model: ycb/mug
  on: pick_table
  xy: [0.3795, -0.3364]
  yaw: 0.5452
  role: pick
- name: c1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8088, 0.3492]
  yaw: 2.736
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.7684, 0.5499]
  yaw: -1.4432
  role: clutter
- name: c3
  model: ycb/wood_block
  on: place_table
  xy: [0.5776, 0.6056]
  yaw: 0.6792
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.5888, 0.3602]
  yaw: -2.832
  role: clutter
- name: c5
  model: ycb/gelatin_box
  on: place_table
  xy: [0.9738, 0.2626]
  yaw: 0.9446
  role: clutter
- name: c6
  model: ycb/cracker_box
  on: place_table
  xy: [0.4035, 0.5753]
  yaw: -1.2932
  role: clutter
- name: c7
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6449, 0.2246]
  yaw: -0.8637
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 29
