name: clutter_pack_042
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.3807, -0.4614]
  yaw: -1.6115
  role: pick
- name: n1
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4256, -0.559]
  yaw: -2.4344
  role: clutter
- name: n2
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.4419, -0.3311]
  yaw: -1.8645
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5276, -0.4487]
  yaw: -0.4373
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.5328, 0.4456]
  yaw: -1.0539
  role: clutter
- name: p2
  model: ycb/pudding_box
  on: place_table
  xy: [0.6063, 0.4655]
  yaw: 1.8416
  role: clutter
- name: p3
  model: ycb/cracker_box
  on: place_table
  xy: [0.495, 0.6011]
  yaw: -1.6031
  role: clutter
- name: p4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.629, 0.351]
  yaw: 1.9496
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8918, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 42
