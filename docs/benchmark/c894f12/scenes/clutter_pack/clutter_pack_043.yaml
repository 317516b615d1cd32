name: clutter_pack_043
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3706, -0.3647]
  yaw: -2.4456
  role: pick
- name: n1
  model: ycb/coffee_can
  on: pick_table
  xy: [0.4734, -0.4642]
  yaw: 1.2051
  role: clutter
- name: n2
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5574, -0.4126]
  yaw: -2.7116
  role: clutter
- name: n3
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5735, -0.2848]
  yaw: -2.0066
  role: clutter
- name: n4
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3333, -0.5523]
  yaw: 1.4688
  role: clutter
- name: p1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.4106, 0.508]
  yaw: -2.4709
  role: clutter
- name: p2
  model: ycb/tumbler
  on: place_table
  xy: [0.5097, 0.5618]
  yaw: -3.0671
  role: clutter
- name: p3
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.4256, 0.6615]
  yaw: 2.8567
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4265, 0.3487]
  yaw: 1.0533
  role: clutter
- name: p5
  model: ycb/chips_can
  on: place_table
  xy: [0.5918, 0.5136]
  yaw: 1.9181
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.83, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 43
