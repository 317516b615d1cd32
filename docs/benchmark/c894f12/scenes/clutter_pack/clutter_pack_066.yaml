name: clutter_pack_066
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
  xy: [0.4521, -0.3726]
  yaw: 0.0526
  role: pick
- name: n1
  model: ycb/pudding_box
  on: pick_table
  xy: [0.4299, -0.4928]
  yaw: -0.9606
  role: clutter
- name: n2
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.6099, -0.4413]
  yaw: -1.0966
  role: clutter
- name: n3
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5839, -0.3186]
  yaw: -3.0895
  role: clutter
- name: p1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.3848, 0.4627]
  yaw: -0.5775
  role: clutter
- name: p2
  model: ycb/mug
  on: place_table
  xy: [0.5383, 0.5079]
  yaw: 0.7674
  role: clutter
- name: p3
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.5966, 0.3754]
  yaw: 0.7173
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.7407, 0.4288]
  yaw: 0.3839
  role: clutter
- name: p5
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.681, 0.2639]
  yaw: -1.6951
  role: clutter
- name: p6
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.932, 0.4193]
  yaw: 2.9557
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 66
