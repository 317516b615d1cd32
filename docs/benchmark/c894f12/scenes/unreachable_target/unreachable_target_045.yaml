name: unreachable_target_045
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5277, -0.3718]
  yaw: 1.3732
  role: pick
- name: c1
  model: ycb/chips_can
  on: place_table
  xy: [0.9568, 0.3691]
  yaw: -3.104
  role: clutter
- name: c2
  model: ycb/mug
  on: place_table
  xy: [0.8391, 0.5557]
  yaw: -1.7856
  role: clutter
- name: c3
  model: ycb/soup_can
  on: place_table
  xy: [0.6347, 0.4939]
  yaw: 1.6461
  role: clutter
- name: c4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.8, 0.2741]
  yaw: -2.8639
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 45
