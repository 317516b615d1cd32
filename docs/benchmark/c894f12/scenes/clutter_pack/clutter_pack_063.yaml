name: clutter_pack_063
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4145, -0.2845]
  yaw: 2.3363
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.4802, -0.3968]
  yaw: 1.0172
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.3689, -0.4208]
  yaw: -1.7003
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.5981, -0.3572]
  yaw: -1.2096
  role: clutter
- name: p1
  model: ycb/mug
  on: place_table
  xy: [0.4922, 0.4973]
  yaw: 1.8235
  role: clutter
- name: p2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6246, 0.4208]
  yaw: -1.9438
  role: clutter
- name: p3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.377, 0.5246]
  yaw: -2.292
  role: clutter
- name: p4
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6766, 0.2794]
  yaw: -0.4175
  role: clutter
- name: p5
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.475, 0.3319]
  yaw: 0.355
  role: clutter
- name: p6
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.5672, 0.6407]
  yaw: 0.8198
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9377, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 63
