name: clutter_pack_075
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
  xy: [0.5065, -0.3397]
  yaw: 0.551
  role: pick
- name: n1
  model: ycb/mug
  on: pick_table
  xy: [0.6536, -0.4012]
  yaw: 1.0273
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.6274, -0.2595]
  yaw: -2.1966
  role: clutter
- name: n3
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3381, -0.3278]
  yaw: -2.6121
  role: clutter
- name: n4
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.505, -0.5035]
  yaw: -0.1816
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.6744, 0.3475]
  yaw: 2.2529
  role: clutter
- name: p2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.7956, 0.4541]
  yaw: 2.0677
  role: clutter
- name: p3
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6228, 0.5363]
  yaw: -1.708
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.9247, 0.4824]
  yaw: -1.3814
  role: clutter
- name: p5
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6423, 0.6422]
  yaw: -0.2798
  role: clutter
- name: p6
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8954, 0.6036]
  yaw: -0.728
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3703, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 75
