name: clutter_pack_069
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
  xy: [0.4435, -0.3838]
  yaw: 1.3941
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.448, -0.5401]
  yaw: 1.347
  role: clutter
- name: n2
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3353, -0.2838]
  yaw: 1.5728
  role: clutter
- name: n3
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5927, -0.3875]
  yaw: 1.8875
  role: clutter
- name: p1
  model: ycb/pudding_box
  on: place_table
  xy: [0.4024, 0.612]
  yaw: -2.8883
  role: clutter
- name: p2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.4196, 0.496]
  yaw: -1.0863
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5418, 0.6119]
  yaw: -1.8883
  role: clutter
- name: p4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.4867, 0.3798]
  yaw: -1.7313
  role: clutter
- name: p5
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6166, 0.3482]
  yaw: -0.9469
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8528, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 69
