name: clutter_pack_019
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4638, -0.4072]
  yaw: -1.2485
  role: pick
- name: n1
  model: ycb/mug
  on: pick_table
  xy: [0.378, -0.5598]
  yaw: -2.3434
  role: clutter
- name: n2
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.5815, -0.3162]
  yaw: -0.9606
  role: clutter
- name: n3
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5961, -0.5203]
  yaw: -0.123
  role: clutter
- name: n4
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4569, -0.2636]
  yaw: 0.255
  role: clutter
- name: n5
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4895, -0.6027]
  yaw: -1.9354
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.5216, 0.4534]
  yaw: -3.033
  role: clutter
- name: p2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6313, 0.3397]
  yaw: 2.5448
  role: clutter
- name: p3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.7383, 0.4446]
  yaw: 0.6318
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0033, 0.15, 0.7158]
  cluster: [p1, p2, p3]
cameras: default
index: 19
