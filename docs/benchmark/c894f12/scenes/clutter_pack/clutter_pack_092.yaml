name: clutter_pack_092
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4527, -0.3441]
  yaw: -0.9319
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.5563, -0.3948]
  yaw: 2.674
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.3941, -0.437]
  yaw: -1.2768
  role: clutter
- name: n3
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5554, -0.2752]
  yaw: -0.234
  role: clutter
- name: n4
  model: ycb/pitcher
  on: pick_table
  xy: [0.5381, -0.5318]
  yaw: 1.3206
  role: clutter
- name: p1
  model: ycb/wood_block
  on: place_table
  xy: [0.5213, 0.3411]
  yaw: -0.1113
  role: clutter
- name: p2
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6673, 0.3312]
  yaw: -0.898
  role: clutter
- name: p3
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7916, 0.4265]
  yaw: 0.9668
  role: clutter
- name: p4
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.8799, 0.371]
  yaw: -1.0853
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.6821]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 92
