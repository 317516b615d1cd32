name: unreachable_target_042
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.5636, -0.3077]
  yaw: 3.0568
  role: pick
- name: c1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6877, 0.6365]
  yaw: 0.4127
  role: clutter
- name: c2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5238, 0.5414]
  yaw: -2.4393
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.8105, 0.4893]
  yaw: 0.2408
  role: clutter
- name: c4
  model: ycb/cracker_box
  on: place_table
  xy: [0.853, 0.3057]
  yaw: -0.3599
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 42
