name: unreachable_target_017
suite: unreachable_target
seed: 2024
level: 7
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
  xy: [0.5019, -0.3594]
  yaw: -0.3458
  role: pick
- name: c1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8214, 0.3997]
  yaw: 1.364
  role: clutter
- name: c2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5856, 0.5416]
  yaw: 0.298
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.5772, 0.3494]
  yaw: -3.0068
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.804, 0.6009]
  yaw: 0.5533
  role: clutter
- name: c5
  model: ycb/pitcher
  on: place_table
  xy: [1.011, 0.2595]
  yaw: 1.4873
  role: clutter
- name: c6
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.384, 0.5282]
  yaw: 1.2313
  role: clutter
- name: c7
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4364, 0.689]
  yaw: -1.4277
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 17
