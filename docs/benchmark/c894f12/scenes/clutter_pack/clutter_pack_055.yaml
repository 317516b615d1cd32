name: clutter_pack_055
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4925, -0.3314]
  yaw: -2.9446
  role: pick
- name: n1
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.4641, -0.4659]
  yaw: 1.1947
  role: clutter
- name: n2
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.6643, -0.3618]
  yaw: 0.4137
  role: clutter
- name: n3
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3754, -0.3781]
  yaw: -1.5742
  role: clutter
- name: n4
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.356, -0.2688]
  yaw: 0.2985
  role: clutter
- name: p1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.37, 0.6697]
  yaw: -2.988
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.5445, 0.6748]
  yaw: 2.9752
  role: clutter
- name: p3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.5335, 0.5302]
  yaw: -1.2188
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8284, 0.2655, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 55
