name: clutter_pack_027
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4656, -0.3972]
  yaw: 0.6387
  role: pick
- name: n1
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5288, -0.4846]
  yaw: -0.6064
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.6132, -0.3096]
  yaw: -2.921
  role: clutter
- name: n3
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.6697, -0.3922]
  yaw: -0.0692
  role: clutter
- name: n4
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.3458, -0.2894]
  yaw: 0.7783
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5023, 0.4225]
  yaw: -1.209
  role: clutter
- name: p2
  model: ycb/tumbler
  on: place_table
  xy: [0.624, 0.376]
  yaw: -2.4225
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.593, 0.4676]
  yaw: -0.6038
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8603, 0.15, 0.7007]
  cluster: [p1, p2, p3]
cameras: default
index: 27
