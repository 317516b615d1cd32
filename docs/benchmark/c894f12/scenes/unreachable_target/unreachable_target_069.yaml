name: unreachable_target_069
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5157, -0.2948]
  yaw: 2.7229
  role: pick
- name: c1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6949, 0.6203]
  yaw: 2.8601
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.467, 0.5579]
  yaw: -1.7017
  role: clutter
- name: c3
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8674, 0.4291]
  yaw: -1.7093
  role: clutter
- name: c4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6456, 0.4455]
  yaw: 2.913
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 69
