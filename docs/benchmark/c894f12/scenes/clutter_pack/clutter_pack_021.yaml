name: clutter_pack_021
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
  xy: [0.4434, -0.2961]
  yaw: -2.8566
  role: pick
- name: n1
  model: ycb/pitcher
  on: pick_table
  xy: [0.411, -0.4928]
  yaw: 1.7399
  role: clutter
- name: n2
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.5711, -0.3636]
  yaw: -0.546
  role: clutter
- name: n3
  model: ycb/chips_can
  on: pick_table
  xy: [0.3235, -0.341]
  yaw: 2.3599
  role: clutter
- name: p1
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.4503, 0.6303]
  yaw: -1.8505
  role: clutter
- name: p2
  model: ycb/wood_block
  on: place_table
  xy: [0.6046, 0.5924]
  yaw: -2.8374
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.7269, 0.6261]
  yaw: 2.4654
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9631, 0.3391, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 21
