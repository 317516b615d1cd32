name: clutter_pack_034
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
  xy: [0.3492, -0.4336]
  yaw: 0.8176
  role: pick
- name: n1
  model: ycb/coffee_can
  on: pick_table
  xy: [0.395, -0.5535]
  yaw: -0.4785
  role: clutter
- name: n2
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.4931, -0.4372]
  yaw: -2.4198
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.4766, -0.2964]
  yaw: 0.0676
  role: clutter
- name: n4
  model: ycb/wood_block
  on: pick_table
  xy: [0.315, -0.3224]
  yaw: -3.1216
  role: clutter
- name: p1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6032, 0.2959]
  yaw: -1.6119
  role: clutter
- name: p2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6058, 0.4307]
  yaw: -2.5708
  role: clutter
- name: p3
  model: ycb/cracker_box
  on: place_table
  xy: [0.4731, 0.5688]
  yaw: -1.0424
  role: clutter
- name: p4
  model: ycb/tumbler
  on: place_table
  xy: [0.618, 0.5622]
  yaw: -1.3803
  role: clutter
- name: p5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5092, 0.3693]
  yaw: 2.3673
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8537, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 34
