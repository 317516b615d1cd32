name: clutter_pack_053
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3617, -0.4169]
  yaw: -2.0026
  role: pick
- name: n1
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5134, -0.4815]
  yaw: 1.8377
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.4261, -0.2827]
  yaw: 0.4834
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.3515, -0.593]
  yaw: -1.6771
  role: clutter
- name: p1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5917, 0.4258]
  yaw: -3.0633
  role: clutter
- name: p2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4971, 0.3462]
  yaw: -2.177
  role: clutter
- name: p3
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6679, 0.5707]
  yaw: -2.3158
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6592, 0.2874]
  yaw: -1.6639
  role: clutter
- name: p5
  model: ycb/mug
  on: place_table
  xy: [0.7268, 0.4473]
  yaw: 1.6103
  role: clutter
- name: p6
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.4676, 0.5015]
  yaw: -0.2824
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9693, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 53
