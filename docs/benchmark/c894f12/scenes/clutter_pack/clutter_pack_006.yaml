name: clutter_pack_006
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
  model: ycb/mug
  on: pick_table
  xy: [0.4228, -0.3636]
  yaw: 0.7867
  role: pick
- name: n1
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.5165, -0.5136]
  yaw: -2.798
  role: clutter
- name: n2
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.5961, -0.397]
  yaw: -2.6083
  role: clutter
- name: n3
  model: ycb/chips_can
  on: pick_table
  xy: [0.546, -0.2592]
  yaw: 0.1586
  role: clutter
- name: n4
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3268, -0.4792]
  yaw: 0.3386
  role: clutter
- name: n5
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3097, -0.2874]
  yaw: 1.3886
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.5841, 0.3139]
  yaw: 1.3512
  role: clutter
- name: p2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.4652, 0.2902]
  yaw: -1.8361
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.452, 0.4189]
  yaw: 1.6016
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5653, 0.4911]
  yaw: 3.0587
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8153, 0.15, 0.7408]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 6
