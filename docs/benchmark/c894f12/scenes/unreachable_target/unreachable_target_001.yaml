name: unreachable_target_001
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4199, -0.3951]
  yaw: -0.5933
  role: pick
- name: c1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7947, 0.5072]
  yaw: 1.3639
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7578, 0.2832]
  yaw: -3.0674
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6348, 0.6393]
  yaw: 0.6887
  role: clutter
- name: c4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5244, 0.5308]
  yaw: 0.6375
  role: clutter
- name: c5
  model: ycb/mug
  on: place_table
  xy: [1.0026, 0.3045]
  yaw: 3.0541
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 1
