name: clutter_pack_084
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3388, -0.4915]
  yaw: -1.061
  role: pick
- name: n1
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4354, -0.6067]
  yaw: -2.766
  role: clutter
- name: n2
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.3704, -0.3429]
  yaw: -0.7864
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.4798, -0.4475]
  yaw: -2.3559
  role: clutter
- name: p1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.4687, 0.5052]
  yaw: -0.4259
  role: clutter
- name: p2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5919, 0.4668]
  yaw: -2.548
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.4039, 0.5971]
  yaw: 0.7581
  role: clutter
- name: p4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.5636, 0.6149]
  yaw: -0.3181
  role: clutter
- name: p5
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6955, 0.5428]
  yaw: 0.6584
  role: clutter
- name: p6
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.7876, 0.4298]
  yaw: -2.0155
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0494, 0.168, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 84
