name: clutter_pack_098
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
  xy: [0.4934, -0.282]
  yaw: -0.204
  role: pick
- name: n1
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5853, -0.3576]
  yaw: -1.4708
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.3474, -0.282]
  yaw: -1.5163
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3957, -0.3699]
  yaw: -1.5949
  role: clutter
- name: n4
  model: ycb/mug
  on: pick_table
  xy: [0.4903, -0.4519]
  yaw: 0.4649
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.4395, 0.5993]
  yaw: 1.1799
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5364, 0.5105]
  yaw: -2.3878
  role: clutter
- name: p3
  model: ycb/pitcher
  on: place_table
  xy: [0.6731, 0.4174]
  yaw: -1.5419
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9297, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 98
