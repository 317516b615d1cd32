name: clutter_pack_005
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
  xy: [0.3758, -0.4145]
  yaw: 2.9302
  role: pick
- name: n1
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.3478, -0.5343]
  yaw: -0.1439
  role: clutter
- name: n2
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.5241, -0.3469]
  yaw: -2.6257
  role: clutter
- name: n3
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4772, -0.5568]
  yaw: 2.981
  role: clutter
- name: p1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6448, 0.4304]
  yaw: -1.6165
  role: clutter
- name: p2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7739, 0.4269]
  yaw: 2.7222
  role: clutter
- name: p3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.9104, 0.387]
  yaw: 1.1897
  role: clutter
- name: p4
  model: ycb/tumbler
  on: place_table
  xy: [0.8687, 0.3211]
  yaw: -0.2623
  role: clutter
- name: p5
  model: ycb/gelatin_box
  on: place_table
  xy: [0.599, 0.5562]
  yaw: -2.2871
  role: clutter
- name: p6
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.7362, 0.3016]
  yaw: 0.1238
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3605, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 5
