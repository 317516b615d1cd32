name: clutter_pack_039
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.3475, -0.4218]
  yaw: 1.0199
  role: pick
- name: n1
  model: ycb/pitcher
  on: pick_table
  xy: [0.541, -0.4386]
  yaw: -2.5771
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3608, -0.5608]
  yaw: -1.9942
  role: clutter
- name: n3
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.4533, -0.3105]
  yaw: 2.4692
  role: clutter
- name: p1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.4999, 0.416]
  yaw: -0.6017
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.4519, 0.2861]
  yaw: 2.4189
  role: clutter
- name: p3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6102, 0.3164]
  yaw: 1.4355
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8624, 0.15, 0.6803]
  cluster: [p1, p2, p3]
cameras: default
index: 39
