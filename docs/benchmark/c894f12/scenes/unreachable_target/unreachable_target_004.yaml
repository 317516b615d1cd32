name: unreachable_target_004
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
  xy: [0.4613, -0.3034]
  yaw: -2.3332
  role: pick
- name: c1
  model: ycb/mug
  on: place_table
  xy: [0.7835, 0.4795]
  yaw: 2.8117
  role: clutter
- name: c2
  model: ycb/tumbler
  on: place_table
  xy: [0.7981, 0.2496]
  yaw: 1.462
  role: clutter
- name: c3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5143, 0.523]
  yaw: -1.1324
  role: clutter
- name: c4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6035, 0.3461]
  yaw: 0.8969
  role: clutter
- name: c5
  model: ycb/pudding_box
  on: place_table
  xy: [0.9415, 0.3284]
  yaw: 2.285
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 4
