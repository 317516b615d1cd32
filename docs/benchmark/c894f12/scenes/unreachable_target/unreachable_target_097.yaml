name: unreachable_target_097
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4259, -0.4224]
  yaw: -0.7105
  role: pick
- name: c1
  model: ycb/softball
  on: place_table
  xy: [0.961, 0.4028]
  yaw: 2.5981
  role: clutter
- name: c2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7133, 0.3927]
  yaw: -0.0271
  role: clutter
- name: c3
  model: ycb/pudding_box
  on: place_table
  xy: [0.8443, 0.57]
  yaw: 0.6608
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.519, 0.4029]
  yaw: 2.1482
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.5741, 0.6612]
  yaw: 3.1339
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 97
