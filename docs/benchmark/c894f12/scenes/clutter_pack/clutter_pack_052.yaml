name: clutter_pack_052
suite: clutter_pack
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4047, -0.3811]
  yaw: -1.6939
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.4544, -0.5373]
  yaw: -2.4365
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.5188, -0.3223]
  yaw: -1.3798
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3352, -0.4896]
  yaw: -2.0306
  role: clutter
- name: n4
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.5636, -0.4462]
  yaw: 1.8737
  role: clutter
- name: n5
  model: ycb/wood_block
  on: pick_table
  xy: [0.3278, -0.281]
  yaw: -2.8904
  role: clutter
- name: p1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.4956, 0.5427]
  yaw: 0.8784
  role: clutter
- name: p2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5511, 0.3876]
  yaw: -2.1148
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.616, 0.2862]
  yaw: -2.5038
  role: clutter
- name: p4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6524, 0.5135]
  yaw: 2.0537
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9282, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 52
