name: unreachable_target_003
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.502, -0.3393]
  yaw: -1.7288
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.6951, 0.6837]
  yaw: -0.3702
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.8436, 0.5513]
  yaw: -2.4268
  role: clutter
- name: c3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6715, 0.4461]
  yaw: -0.4723
  role: clutter
- name: c4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.8046, 0.3612]
  yaw: 0.9623
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 3
