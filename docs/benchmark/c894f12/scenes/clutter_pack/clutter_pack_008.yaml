name: clutter_pack_008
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
  xy: [0.4538, -0.3521]
  yaw: 1.1638
  role: pick
- name: n1
  model: ycb/pudding_box
  on: pick_table
  xy: [0.3274, -0.3588]
  yaw: 0.621
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.5168, -0.4373]
  yaw: 1.6463
  role: clutter
- name: n3
  model: ycb/mug
  on: pick_table
  xy: [0.3624, -0.4911]
  yaw: 2.3642
  role: clutter
- name: n4
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.597, -0.3528]
  yaw: -1.8587
  role: clutter
- name: p1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5798, 0.3654]
  yaw: 1.525
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.4395, 0.3319]
  yaw: 0.4432
  role: clutter
- name: p3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6928, 0.4534]
  yaw: -1.3777
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.8744, 0.3923]
  yaw: -0.4299
  role: clutter
- name: p5
  model: ycb/coffee_can
  on: place_table
  xy: [0.6443, 0.5826]
  yaw: -1.0054
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 8
