name: unreachable_target_019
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3489, -0.3371]
  yaw: 3.0247
  role: pick
- name: c1
  model: ycb/softball
  on: place_table
  xy: [0.5942, 0.6742]
  yaw: -2.6211
  role: clutter
- name: c2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.3969, 0.6096]
  yaw: -2.8964
  role: clutter
- name: c3
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.5658, 0.489]
  yaw: 1.0964
  role: clutter
- name: c4
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.8464, 0.5273]
  yaw: 2.595
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.9346, 0.2735]
  yaw: 3.1145
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 19
