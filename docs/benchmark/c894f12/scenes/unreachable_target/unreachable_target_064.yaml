name: unreachable_target_064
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
  xy: [0.5671, -0.2924]
  yaw: -2.3383
  role: pick
- name: c1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6602, 0.5383]
  yaw: -1.08
  role: clutter
- name: c2
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.5226, 0.6876]
  yaw: -0.0009
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5969, 0.2703]
  yaw: 3.0074
  role: clutter
- name: c4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.8876, 0.4576]
  yaw: -2.5823
  role: clutter
- name: c5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4262, 0.4915]
  yaw: 1.513
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 64
