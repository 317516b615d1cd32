name: unreachable_target_027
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
  model: ycb/mug
  on: pick_table
  xy: [0.4034, -0.4457]
  yaw: -3.0585
  role: pick
- name: c1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.8261, 0.5085]
  yaw: 1.6063
  role: clutter
- name: c2
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8871, 0.2322]
  yaw: 1.5435
  role: clutter
- name: c3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5855, 0.4822]
  yaw: 1.9284
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.6746, 0.3106]
  yaw: 2.256
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 27
