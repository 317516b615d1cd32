name: clutter_pack_068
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.5189, -0.2878]
  yaw: 1.9973
  role: pick
- name: n1
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.4397, -0.4212]
  yaw: 0.9766
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.3849, -0.3209]
  yaw: 0.4113
  role: clutter
- name: n3
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.6224, -0.3998]
  yaw: -1.1998
  role: clutter
- name: n4
  model: ycb/wood_block
  on: pick_table
  xy: [0.6482, -0.2697]
  yaw: -1.5405
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.4476, 0.4991]
  yaw: -2.1671
  role: clutter
- name: p2
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.402, 0.3161]
  yaw: 0.507
  role: clutter
- name: p3
  model: ycb/pudding_box
  on: place_table
  xy: [0.5286, 0.3526]
  yaw: 2.1195
  role: clutter
- name: p4
  model: ycb/tumbler
  on: place_table
  xy: [0.4656, 0.2432]
  yaw: -0.5698
  role: clutter
- name: p5
  model: ycb/cracker_box
  on: place_table
  xy: [0.6124, 0.4225]
  yaw: 2.6253
  role: clutter
- name: p6
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6553, 0.5323]
  yaw: 0.6091
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.904, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 68
