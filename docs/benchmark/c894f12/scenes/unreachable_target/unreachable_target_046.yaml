name: unreachable_target_046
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3854, -0.4864]
  yaw: 2.7966
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.8139, 0.3278]
  yaw: -1.2305
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6256, 0.4065]
  yaw: 2.4914
  role: clutter
- name: c3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7341, 0.5999]
  yaw: -1.1378
  role: clutter
- name: c4
  model: ycb/wood_block
  on: place_table
  xy: [0.4815, 0.5026]
  yaw: 2.0455
  role: clutter
- name: c5
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.9285, 0.4466]
  yaw: -0.6672
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 46
