name: clutter_pack_078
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
  model: ycb/mug
  on: pick_table
  xy: [0.4226, -0.4424]
  yaw: 2.067
  role: pick
- name: n1
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5084, -0.3567]
  yaw: 2.3132
  role: clutter
- name: n2
  model: ycb/cracker_box
  on: pick_table
  xy: [0.458, -0.6098]
  yaw: -0.0464
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3546, -0.3033]
  yaw: -0.3642
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.377, 0.5089]
  yaw: 0.2123
  role: clutter
- name: p2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5278, 0.4604]
  yaw: -0.6803
  role: clutter
- name: p3
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.462, 0.3427]
  yaw: -2.2075
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6653, 0.515]
  yaw: -2.5833
  role: clutter
- name: p5
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7645, 0.6431]
  yaw: 1.8475
  role: clutter
- name: p6
  model: ycb/gelatin_box
  on: place_table
  xy: [0.5471, 0.3073]
  yaw: 1.3083
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0361, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 78
