name: unreachable_target_055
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4228, -0.2584]
  yaw: -3.0652
  role: pick
- name: c1
  model: ycb/sugar_box
  on: place_table
  xy: [0.8362, 0.52]
  yaw: -2.0299
  role: clutter
- name: c2
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7298, 0.3245]
  yaw: -0.465
  role: clutter
- name: c3
  model: ycb/chips_can
  on: place_table
  xy: [0.9348, 0.388]
  yaw: -1.4426
  role: clutter
- name: c4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6055, 0.5784]
  yaw: -0.9001
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.4979, 0.4214]
  yaw: -0.4424
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 55
