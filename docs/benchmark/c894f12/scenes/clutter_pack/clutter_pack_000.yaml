name: clutter_pack_000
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4351, -0.4368]
  yaw: 0.4687
  role: pick
- name: n1
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4661, -0.505]
  yaw: -2.6421
  role: clutter
- name: n2
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.5047, -0.2795]
  yaw: 0.078
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3761, -0.3145]
  yaw: 2.8719
  role: clutter
- name: n4
  model: ycb/chips_can
  on: pick_table
  xy: [0.3172, -0.5278]
  yaw: -1.6866
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5964, 0.2622]
  yaw: 2.5108
  role: clutter
- name: p2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.5389, 0.4131]
  yaw: 1.5462
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.6244, 0.532]
  yaw: -3.0048
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4252, 0.2899]
  yaw: 2.0516
  role: clutter
- name: p5
  model: ycb/pudding_box
  on: place_table
  xy: [0.4164, 0.4598]
  yaw: 2.5362
  role: clutter
- name: p6
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.394, 0.602]
  yaw: -3.0804
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8764, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 0
