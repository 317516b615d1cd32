name: clutter_pack_014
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
  xy: [0.3721, -0.4047]
  yaw: -1.3536
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.4953, -0.5003]
  yaw: -0.7087
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5014, -0.3732]
  yaw: 0.1272
  role: clutter
- name: n3
  model: ycb/wood_block
  on: pick_table
  xy: [0.3376, -0.5984]
  yaw: 1.0258
  role: clutter
- name: n4
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3187, -0.2726]
  yaw: -2.3922
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.5748, 0.3159]
  yaw: -2.169
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.7017, 0.2568]
  yaw: -2.0328
  role: clutter
- name: p3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6876, 0.4071]
  yaw: -1.3392
  role: clutter
- name: p4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8297, 0.3462]
  yaw: -1.0681
  role: clutter
- name: p5
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.8006, 0.504]
  yaw: 3.0414
  role: clutter
- name: p6
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.3957, 0.2462]
  yaw: 1.778
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0925, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 14
