name: clutter_pack_086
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
  model: ycb/mug
  on: pick_table
  xy: [0.3797, -0.4867]
  yaw: 0.2012
  role: pick
- name: n1
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4316, -0.6241]
  yaw: -0.1573
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.4392, -0.3171]
  yaw: 1.1018
  role: clutter
- name: n3
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.5442, -0.514]
  yaw: 2.7086
  role: clutter
- name: n4
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.3243, -0.3565]
  yaw: -1.4208
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6725, 0.4271]
  yaw: 1.0834
  role: clutter
- name: p2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7947, 0.5213]
  yaw: 1.1418
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.806, 0.6484]
  yaw: 1.3173
  role: clutter
- name: p4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5789, 0.4836]
  yaw: 2.907
  role: clutter
- name: p5
  model: ycb/wood_block
  on: place_table
  xy: [0.9219, 0.4396]
  yaw: 1.7259
  role: clutter
- name: p6
  model: ycb/cracker_box
  on: place_table
  xy: [0.6026, 0.2898]
  yaw: -1.9525
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.345, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 86
