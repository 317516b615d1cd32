name: unreachable_target_086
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5398, -0.3416]
  yaw: 2.4476
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.9375, 0.3905]
  yaw: -0.9155
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.7124, 0.4275]
  yaw: -1.6664
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.7715, 0.2671]
  yaw: -0.0425
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6312, 0.665]
  yaw: 1.2167
  role: clutter
- name: c5
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5024, 0.4703]
  yaw: -0.9375
  role: clutter
- name: c6
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.8172, 0.5968]
  yaw: 1.6207
  role: clutter
- name: c7
  model: ycb/mug
  on: place_table
  xy: [0.4111, 0.6582]
  yaw: -1.0977
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 86
