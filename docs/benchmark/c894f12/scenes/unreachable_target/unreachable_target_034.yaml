name: unreachable_target_034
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3664, -0.4533]
  yaw: 2.8042
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7976, 0.2983]
  yaw: -0.0349
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.556, 0.4445]
  yaw: 0.1201
  role: clutter
- name: c3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7579, 0.6233]
  yaw: -1.2597
  role: clutter
- name: c4
  model: ycb/soup_can
  on: place_table
  xy: [0.5776, 0.6716]
  yaw: 1.9145
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.3863, 0.5913]
  yaw: -1.9667
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 34
