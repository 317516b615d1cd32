name: clutter_pack_048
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5031, -0.3199]
  yaw: -0.6411
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.408, -0.4142]
  yaw: 0.444
  role: clutter
- name: n2
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.6568, -0.288]
  yaw: -1.816
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.5707, -0.5184]
  yaw: 1.0498
  role: clutter
- name: n4
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.338, -0.2905]
  yaw: 2.036
  role: clutter
- name: p1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6772, 0.3128]
  yaw: 3.1198
  role: clutter
- name: p2
  model: ycb/pudding_box
  on: place_table
  xy: [0.815, 0.2411]
  yaw: 2.1806
  role: clutter
- name: p3
  model: ycb/chips_can
  on: place_table
  xy: [0.5525, 0.3187]
  yaw: 2.9748
  role: clutter
- name: p4
  model: ycb/cracker_box
  on: place_table
  xy: [0.5708, 0.4568]
  yaw: -0.2663
  role: clutter
- name: p5
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7756, 0.44]
  yaw: -1.8471
  role: clutter
- name: p6
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.8807, 0.3681]
  yaw: 0.0038
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.7068]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 48
