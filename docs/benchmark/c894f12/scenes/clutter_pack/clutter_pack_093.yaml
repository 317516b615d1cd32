name: clutter_pack_093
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4659, -0.4007]
  yaw: -1.8263
  role: pick
- name: n1
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.4966, -0.5826]
  yaw: 3.0218
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.3952, -0.2565]
  yaw: 2.9834
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.6148, -0.3697]
  yaw: 1.7153
  role: clutter
- name: n4
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.3733, -0.5364]
  yaw: -0.3885
  role: clutter
- name: p1
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5813, 0.4394]
  yaw: 1.1625
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.6999, 0.4955]
  yaw: 1.4748
  role: clutter
- name: p3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6068, 0.5892]
  yaw: 1.4733
  role: clutter
- name: p4
  model: ycb/cracker_box
  on: place_table
  xy: [0.5418, 0.3416]
  yaw: 2.3041
  role: clutter
- name: p5
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.3912, 0.3085]
  yaw: -1.7916
  role: clutter
- name: p6
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8023, 0.4958]
  yaw: -1.1694
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0318, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 93
