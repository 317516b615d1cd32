name: clutter_pack_015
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.3164, -0.3997]
  yaw: -2.023
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.4021, -0.5095]
  yaw: 1.0235
  role: clutter
- name: n2
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.4464, -0.317]
  yaw: -1.4335
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3354, -0.555]
  yaw: -2.7756
  role: clutter
- name: n4
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3096, -0.2662]
  yaw: 1.1818
  role: clutter
- name: n5
  model: ycb/pudding_box
  on: pick_table
  xy: [0.4469, -0.4255]
  yaw: -0.0465
  role: clutter
- name: p1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7227, 0.308]
  yaw: -2.0473
  role: clutter
- name: p2
  model: ycb/mug
  on: place_table
  xy: [0.8576, 0.422]
  yaw: -2.7194
  role: clutter
- name: p3
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.9384, 0.3171]
  yaw: -2.548
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4601, 1.1, 0.15, 0.6823]
  cluster: [p1, p2, p3]
cameras: default
index: 15
