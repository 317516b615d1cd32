name: unreachable_target_053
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4577, -0.3008]
  yaw: -0.9343
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.805, 0.4044]
  yaw: 0.2938
  role: clutter
- name: c2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.8964, 0.2415]
  yaw: -2.7376
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.649, 0.2282]
  yaw: 2.091
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.6046, 0.6385]
  yaw: -0.6974
  role: clutter
- name: c5
  model: ycb/softball
  on: place_table
  xy: [0.5832, 0.4191]
  yaw: -2.2278
  role: clutter
- name: c6
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8439, 0.6092]
  yaw: 1.3827
  role: clutter
- name: c7
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.41, 0.5238]
  yaw: 1.4605
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 53
