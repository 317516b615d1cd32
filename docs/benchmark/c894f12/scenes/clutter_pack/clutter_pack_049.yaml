name: clutter_pack_049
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3292, -0.4572]
  yaw: 2.5308
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.4548, -0.3641]
  yaw: 1.7621
  role: clutter
- name: n2
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.4574, -0.5536]
  yaw: -2.3973
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.3373, -0.6017]
  yaw: 1.4675
  role: clutter
- name: n4
  model: ycb/chips_can
  on: pick_table
  xy: [0.3288, -0.3028]
  yaw: -0.5082
  role: clutter
- name: n5
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4961, -0.4854]
  yaw: -0.5613
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.519, 0.4387]
  yaw: -0.5566
  role: clutter
- name: p2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5594, 0.2871]
  yaw: 2.8647
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.6677, 0.2475]
  yaw: -1.0033
  role: clutter
- name: p4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.4104, 0.5384]
  yaw: -1.208
  role: clutter
- name: p5
  model: ycb/cracker_box
  on: place_table
  xy: [0.697, 0.417]
  yaw: 0.8051
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9741, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 49
