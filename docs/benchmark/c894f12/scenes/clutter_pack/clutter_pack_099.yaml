name: clutter_pack_099
suite: clutter_pack
seed: 2024
level: 3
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3908, -0.3932]
  yaw: -1.1644
  role: pick
- name: n1
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3885, -0.5639]
  yaw: -1.9352
  role: clutter
- name: n2
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5442, -0.4685]
  yaw: 1.8735
  role: clutter
- name: n3
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5273, -0.3368]
  yaw: 2.6716
  role: clutter
- name: p1
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.4244, 0.6461]
  yaw: 1.8434
  role: clutter
- name: p2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.4641, 0.5778]
  yaw: 2.1203
  role: clutter
- name: p3
  model: ycb/chips_can
  on: place_table
  xy: [0.5758, 0.6313]
  yaw: -1.4473
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8137, 0.332, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 99
