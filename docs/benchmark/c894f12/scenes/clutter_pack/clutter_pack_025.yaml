name: clutter_pack_025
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3748, -0.3629]
  yaw: -1.6378
  role: pick
- name: n1
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5273, -0.4201]
  yaw: -1.0762
  role: clutter
- name: n2
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3505, -0.5236]
  yaw: 1.5131
  role: clutter
- name: n3
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.544, -0.3072]
  yaw: 0.6239
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.691, 0.3609]
  yaw: -2.6377
  role: clutter
- name: p2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.5745, 0.3975]
  yaw: -2.8557
  role: clutter
- name: p3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8003, 0.3656]
  yaw: 2.8681
  role: clutter
- name: p4
  model: ycb/mug
  on: place_table
  xy: [0.7867, 0.2432]
  yaw: 2.3996
  role: clutter
- name: p5
  model: ycb/tumbler
  on: place_table
  xy: [0.7556, 0.4595]
  yaw: 0.3471
  role: clutter
- name: p6
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6439, 0.2378]
  yaw: 2.9319
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3413, 1.0564, 0.15, 0.6959]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 25
