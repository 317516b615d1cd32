name: unreachable_target_083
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5462, -0.3062]
  yaw: -0.6596
  role: pick
- name: c1
  model: ycb/pitcher
  on: place_table
  xy: [0.8123, 0.6521]
  yaw: 2.8725
  role: clutter
- name: c2
  model: ycb/chips_can
  on: place_table
  xy: [0.9008, 0.4211]
  yaw: -1.3824
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6949, 0.4976]
  yaw: -2.411
  role: clutter
- name: c4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6988, 0.2735]
  yaw: -2.9709
  role: clutter
- name: c5
  model: ycb/soup_can
  on: place_table
  xy: [0.5643, 0.3885]
  yaw: 2.4249
  role: clutter
- name: c6
  model: ycb/pudding_box
  on: place_table
  xy: [0.4237, 0.6164]
  yaw: 1.8014
  role: clutter
- name: c7
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.9249, 0.2406]
  yaw: -1.974
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 83
