name: clutter_pack_037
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
  xy: [0.3425, -0.4572]
  yaw: -2.8389
  role: pick
- name: n1
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5194, -0.4416]
  yaw: -0.441
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.313, -0.3631]
  yaw: 0.2289
  role: clutter
- name: n3
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3159, -0.5621]
  yaw: -0.0386
  role: clutter
- name: p1
  model: ycb/wood_block
  on: place_table
  xy: [0.6509, 0.4581]
  yaw: -0.5867
  role: clutter
- name: p2
  model: ycb/pitcher
  on: place_table
  xy: [0.5791, 0.293]
  yaw: -1.8682
  role: clutter
- name: p3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5823, 0.603]
  yaw: 1.2438
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3047, 0.9098, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 37
