name: clutter_pack_022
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
  model: ycb/mug
  on: pick_table
  xy: [0.4145, -0.3612]
  yaw: -0.0863
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5721, -0.3547]
  yaw: 2.3833
  role: clutter
- name: n2
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.4097, -0.4995]
  yaw: -0.5089
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.5597, -0.4857]
  yaw: 1.2359
  role: clutter
- name: n4
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3043, -0.3403]
  yaw: 2.957
  role: clutter
- name: n5
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5392, -0.258]
  yaw: 1.5436
  role: clutter
- name: p1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.5919, 0.3169]
  yaw: 3.0705
  role: clutter
- name: p2
  model: ycb/coffee_can
  on: place_table
  xy: [0.4554, 0.3785]
  yaw: 2.6953
  role: clutter
- name: p3
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6867, 0.2147]
  yaw: -0.1688
  role: clutter
- name: p4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6207, 0.4221]
  yaw: 1.2155
  role: clutter
- name: p5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.4289, 0.4674]
  yaw: 1.8613
  role: clutter
- name: p6
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7583, 0.4603]
  yaw: -2.9815
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0112, 0.15, 0.7137]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 22
