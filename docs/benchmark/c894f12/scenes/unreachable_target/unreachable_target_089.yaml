name: unreachable_target_089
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
  model: ycb/mug
  on: pick_table
  xy: [0.3863, -0.3768]
  yaw: 0.1459
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.75, 0.4715]
  yaw: 1.1346
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6043, 0.3262]
  yaw: -0.1025
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9134, 0.3374]
  yaw: -1.0793
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.599, 0.6136]
  yaw: -0.3576
  role: clutter
- name: c5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7476, 0.2273]
  yaw: 2.4416
  role: clutter
- name: c6
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.4528, 0.4768]
  yaw: -0.2643
  role: clutter
- name: c7
  model: ycb/coffee_can
  on: place_table
  xy: [0.7808, 0.6731]
  yaw: 2.4089
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 89
