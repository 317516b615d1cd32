name: unreachable_target_065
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.2976, -0.4601]
  yaw: -1.7352
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7983, 0.3656]
  yaw: -2.041
  role: clutter
- name: c2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5367, 0.3953]
  yaw: -0.4153
  role: clutter
- name: c3
  model: ycb/wood_block
  on: place_table
  xy: [0.6669, 0.6315]
  yaw: -1.6919
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4037, 0.649]
  yaw: 1.1984
  role: clutter
- name: c5
  model: ycb/coffee_can
  on: place_table
  xy: [0.8784, 0.5389]
  yaw: 1.0638
  role: clutter
- name: c6
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6613, 0.2423]
  yaw: 2.2376
  role: clutter
- name: c7
  model: ycb/mug
  on: place_table
  xy: [0.9449, 0.2477]
  yaw: -2.3051
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 65
