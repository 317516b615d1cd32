name: clutter_pack_004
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
  xy: [0.4564, -0.3047]
  yaw: 0.9012
  role: pick
- name: n1
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4228, -0.4732]
  yaw: 0.7346
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5648, -0.3777]
  yaw: 2.5207
  role: clutter
- name: n3
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.3247, -0.3691]
  yaw: 2.3839
  role: clutter
- name: n4
  model: ycb/tumbler
  on: pick_table
  xy: [0.5899, -0.2925]
  yaw: 0.646
  role: clutter
- name: p1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7213, 0.3242]
  yaw: 1.2599
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.576, 0.2803]
  yaw: 1.2468
  role: clutter
- name: p3
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7564, 0.4215]
  yaw: 0.1732
  role: clutter
- name: p4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6491, 0.5083]
  yaw: 0.9487
  role: clutter
- name: p5
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5858, 0.4389]
  yaw: -2.2561
  role: clutter
- name: p6
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5324, 0.5806]
  yaw: 2.3543
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.01, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 4
