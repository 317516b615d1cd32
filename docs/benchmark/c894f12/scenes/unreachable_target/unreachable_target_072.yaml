name: unreachable_target_072
suite: unreachable_target
seed: 2024
level: 4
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
  xy: [0.4551, -0.2612]
  yaw: 1.4727
  role: pick
- name: c1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.9118, 0.3741]
  yaw: 1.67
  role: clutter
- name: c2
  model: ycb/pudding_box
  on: place_table
  xy: [0.6862, 0.3967]
  yaw: 0.5736
  role: clutter
- name: c3
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4467, 0.4774]
  yaw: 2.7641
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.827, 0.5602]
  yaw: 2.9703
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 72
