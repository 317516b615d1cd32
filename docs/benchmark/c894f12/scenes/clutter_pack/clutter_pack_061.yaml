name: clutter_pack_061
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
  xy: [0.5053, -0.3303]
  yaw: -1.3869
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.6549, -0.3698]
  yaw: -0.0428
  role: clutter
- name: n2
  model: ycb/chips_can
  on: pick_table
  xy: [0.5057, -0.4707]
  yaw: 1.7915
  role: clutter
- name: n3
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3841, -0.4161]
  yaw: -0.4491
  role: clutter
- name: n4
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3811, -0.2764]
  yaw: -2.1965
  role: clutter
- name: p1
  model: ycb/coffee_can
  on: place_table
  xy: [0.6437, 0.3054]
  yaw: 2.8119
  role: clutter
- name: p2
  model: ycb/pudding_box
  on: place_table
  xy: [0.6732, 0.4393]
  yaw: -1.4864
  role: clutter
- name: p3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.765, 0.2591]
  yaw: -0.3923
  role: clutter
- name: p4
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.9353, 0.2787]
  yaw: -2.0026
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3928, 1.1, 0.15, 0.6956]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 61
