name: clutter_pack_091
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
  xy: [0.5235, -0.309]
  yaw: -2.328
  role: pick
- name: n1
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.6146, -0.446]
  yaw: 0.8168
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3359, -0.2884]
  yaw: -1.3478
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.498, -0.5018]
  yaw: 0.5886
  role: clutter
- name: n4
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.7205, -0.2818]
  yaw: 1.7531
  role: clutter
- name: n5
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3637, -0.4303]
  yaw: -3.0877
  role: clutter
- name: p1
  model: ycb/mug
  on: place_table
  xy: [0.4767, 0.5153]
  yaw: -1.2822
  role: clutter
- name: p2
  model: ycb/sugar_box
  on: place_table
  xy: [0.3694, 0.5974]
  yaw: -2.7537
  role: clutter
- name: p3
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6164, 0.452]
  yaw: -2.8591
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8737, 0.1949, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 91
