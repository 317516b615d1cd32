name: unreachable_target_067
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
  xy: [0.4977, -0.407]
  yaw: -0.9765
  role: pick
- name: c1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7539, 0.4137]
  yaw: -2.6682
  role: clutter
- name: c2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7602, 0.639]
  yaw: 1.7217
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.5162, 0.4376]
  yaw: 2.9973
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.9423, 0.4614]
  yaw: 0.6433
  role: clutter
- name: c5
  model: ycb/pitcher
  on: place_table
  xy: [0.8498, 0.2402]
  yaw: -3.0554
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 67
