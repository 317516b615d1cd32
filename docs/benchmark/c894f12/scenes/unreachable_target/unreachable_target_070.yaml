name: unreachable_target_070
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.4691, -0.2757]
  yaw: -1.4573
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8321, 0.613]
  yaw: 2.6719
  role: clutter
- name: c2
  model: ycb/soup_can
  on: place_table
  xy: [0.5372, 0.5824]
  yaw: 2.4921
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.6818, 0.4027]
  yaw: 0.6289
  role: clutter
- name: c4
  model: ycb/softball
  on: place_table
  xy: [0.8359, 0.2422]
  yaw: 2.5102
  role: clutter
- name: c5
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9403, 0.4182]
  yaw: 1.7662
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 70
