name: unreachable_target_030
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5046, -0.3949]
  yaw: -0.2197
  role: pick
- name: c1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7745, 0.6159]
  yaw: 0.9344
  role: clutter
- name: c2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9165, 0.4275]
  yaw: 2.6645
  role: clutter
- name: c3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.7555, 0.2655]
  yaw: 2.0607
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.5728, 0.406]
  yaw: 1.2177
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 30
