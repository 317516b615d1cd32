name: clutter_pack_007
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.391, -0.3554]
  yaw: -2.3219
  role: pick
- name: n1
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4275, -0.5293]
  yaw: -2.0025
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.5582, -0.2872]
  yaw: 2.2958
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.5087, -0.4129]
  yaw: 0.7756
  role: clutter
- name: n4
  model: ycb/pudding_box
  on: pick_table
  xy: [0.3251, -0.4756]
  yaw: 2.3141
  role: clutter
- name: p1
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7088, 0.3194]
  yaw: -1.3142
  role: clutter
- name: p2
  model: ycb/coffee_can
  on: place_table
  xy: [0.8273, 0.3477]
  yaw: 1.5021
  role: clutter
- name: p3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6651, 0.4383]
  yaw: -2.551
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4008, 1.0782, 0.15, 0.7026]
  cluster: [p1, p2, p3]
cameras: default
index: 7
