name: unreachable_target_015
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3998, -0.4954]
  yaw: -2.9108
  role: pick
- name: c1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7146, 0.6109]
  yaw: -0.479
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.781, 0.3212]
  yaw: 2.7364
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9071, 0.502]
  yaw: 0.1813
  role: clutter
- name: c4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4783, 0.5781]
  yaw: -2.1736
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 15
