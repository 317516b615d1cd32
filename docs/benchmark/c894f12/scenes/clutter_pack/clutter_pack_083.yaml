name: clutter_pack_083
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3524, -0.4433]
  yaw: 1.5556
  role: pick
- name: n1
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.4852, -0.2969]
  yaw: 2.8469
  role: clutter
- name: n2
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.4873, -0.5434]
  yaw: 3.0255
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.3745, -0.2904]
  yaw: 3.1272
  role: clutter
- name: n4
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.4903, -0.4322]
  yaw: 1.7972
  role: clutter
- name: p1
  model: ycb/pudding_box
  on: place_table
  xy: [0.4524, 0.5447]
  yaw: 0.1204
  role: clutter
- name: p2
  model: ycb/soup_can
  on: place_table
  xy: [0.3629, 0.4571]
  yaw: 1.6399
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.4762, 0.4276]
  yaw: -1.6526
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.721, 0.1669, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 83
