name: clutter_pack_026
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.4697, -0.3571]
  yaw: 2.5626
  role: pick
- name: n1
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4059, -0.4445]
  yaw: 2.5394
  role: clutter
- name: n2
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.5162, -0.5109]
  yaw: 2.7611
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.6288, -0.3157]
  yaw: -2.6079
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6301, 0.238]
  yaw: 1.9622
  role: clutter
- name: p2
  model: ycb/coffee_can
  on: place_table
  xy: [0.7629, 0.2271]
  yaw: 2.537
  role: clutter
- name: p3
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6385, 0.3782]
  yaw: 1.5817
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6462, 0.5131]
  yaw: -1.4716
  role: clutter
- name: p5
  model: ycb/cracker_box
  on: place_table
  xy: [0.8025, 0.5837]
  yaw: -2.499
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3693, 1.0845, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 26
