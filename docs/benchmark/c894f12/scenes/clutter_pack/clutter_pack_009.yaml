name: clutter_pack_009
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3734, -0.4153]
  yaw: -3.1186
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3219, -0.5498]
  yaw: -0.0905
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5139, -0.3851]
  yaw: 2.7694
  role: clutter
- name: n3
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.5244, -0.5035]
  yaw: 2.7274
  role: clutter
- name: n4
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4006, -0.2972]
  yaw: 1.3582
  role: clutter
- name: n5
  model: ycb/chips_can
  on: pick_table
  xy: [0.3158, -0.2845]
  yaw: 1.8141
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.4589, 0.4073]
  yaw: 0.2039
  role: clutter
- name: p2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5874, 0.4634]
  yaw: 0.0225
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7362, 0.5271]
  yaw: 2.9087
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.7326, 0.3381]
  yaw: -1.6537
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9931, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 9
