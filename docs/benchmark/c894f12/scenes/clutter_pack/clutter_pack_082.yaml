name: clutter_pack_082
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
  xy: [0.4021, -0.3441]
  yaw: 1.565
  role: pick
- name: n1
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5146, -0.4275]
  yaw: -1.0014
  role: clutter
- name: n2
  model: ycb/chips_can
  on: pick_table
  xy: [0.5333, -0.3164]
  yaw: 0.0639
  role: clutter
- name: n3
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.3347, -0.4848]
  yaw: 1.4626
  role: clutter
- name: p1
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.4682, 0.6286]
  yaw: 2.6746
  role: clutter
- name: p2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6154, 0.6109]
  yaw: 2.6882
  role: clutter
- name: p3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.4636, 0.4877]
  yaw: 0.4373
  role: clutter
- name: p4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7556, 0.5773]
  yaw: -1.3305
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9951, 0.2258, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 82
