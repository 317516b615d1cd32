name: clutter_pack_085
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
  xy: [0.3885, -0.3324]
  yaw: -1.5188
  role: pick
- name: n1
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.4992, -0.455]
  yaw: -1.3294
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3271, -0.5006]
  yaw: -0.0722
  role: clutter
- name: n3
  model: ycb/wood_block
  on: pick_table
  xy: [0.5462, -0.3218]
  yaw: 1.8747
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5036, 0.3721]
  yaw: -2.4231
  role: clutter
- name: p2
  model: ycb/sugar_box
  on: place_table
  xy: [0.3853, 0.3072]
  yaw: -2.9414
  role: clutter
- name: p3
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.4545, 0.2268]
  yaw: -0.8565
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.7693, 0.15, 0.6377]
  cluster: [p1, p2, p3]
cameras: default
index: 85
