name: clutter_pack_067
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4816, -0.3237]
  yaw: -2.5968
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.6496, -0.382]
  yaw: -2.9933
  role: clutter
- name: n2
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.5484, -0.4449]
  yaw: 0.5446
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.4266, -0.5231]
  yaw: 0.4335
  role: clutter
- name: n4
  model: ycb/mug
  on: pick_table
  xy: [0.3195, -0.4158]
  yaw: 1.4927
  role: clutter
- name: n5
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3229, -0.2832]
  yaw: -2.4116
  role: clutter
- name: p1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6849, 0.2896]
  yaw: 0.6504
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.8045, 0.3198]
  yaw: -0.3171
  role: clutter
- name: p3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8139, 0.4204]
  yaw: -2.1288
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.6803, 0.512]
  yaw: -0.3951
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4198, 1.0744, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 67
