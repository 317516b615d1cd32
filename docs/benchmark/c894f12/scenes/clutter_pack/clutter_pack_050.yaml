name: clutter_pack_050
suite: clutter_pack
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
  xy: [0.4395, -0.3378]
  yaw: -3.0672
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.3294, -0.3749]
  yaw: -1.2632
  role: clutter
- name: n2
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.4567, -0.4328]
  yaw: 1.7527
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.6169, -0.3993]
  yaw: 0.3496
  role: clutter
- name: n4
  model: ycb/wood_block
  on: pick_table
  xy: [0.5501, -0.2807]
  yaw: -1.4122
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4555, 0.4033]
  yaw: 2.1911
  role: clutter
- name: p2
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.4237, 0.5407]
  yaw: -0.6205
  role: clutter
- name: p3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.3776, 0.2595]
  yaw: 2.251
  role: clutter
- name: p4
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5929, 0.5631]
  yaw: 2.508
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8577, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 50
