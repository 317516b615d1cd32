name: clutter_pack_077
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4146, -0.4034]
  yaw: 1.1696
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5825, -0.4352]
  yaw: -2.4157
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3278, -0.5459]
  yaw: 3.0756
  role: clutter
- name: n3
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4729, -0.566]
  yaw: 0.115
  role: clutter
- name: n4
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.5509, -0.3144]
  yaw: -1.2438
  role: clutter
- name: n5
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.3359, -0.2798]
  yaw: 0.3163
  role: clutter
- name: p1
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6111, 0.4035]
  yaw: 0.6736
  role: clutter
- name: p2
  model: ycb/sugar_box
  on: place_table
  xy: [0.5647, 0.5028]
  yaw: 1.8652
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.4265, 0.5018]
  yaw: -0.6932
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7091, 0.5122]
  yaw: 0.113
  role: clutter
- name: p5
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6183, 0.6344]
  yaw: 1.6262
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9603, 0.1537, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 77
