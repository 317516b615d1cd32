name: clutter_pack_088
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5252, -0.3025]
  yaw: 0.7328
  role: pick
- name: n1
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.5827, -0.4302]
  yaw: -0.3194
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.4322, -0.3741]
  yaw: -0.9407
  role: clutter
- name: n3
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.6961, -0.3259]
  yaw: 2.4727
  role: clutter
- name: n4
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3623, -0.2824]
  yaw: -2.9694
  role: clutter
- name: p1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.3786, 0.4935]
  yaw: -1.3492
  role: clutter
- name: p2
  model: ycb/wood_block
  on: place_table
  xy: [0.4124, 0.3664]
  yaw: 2.4472
  role: clutter
- name: p3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5222, 0.2669]
  yaw: 0.2648
  role: clutter
- name: p4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5303, 0.4555]
  yaw: -0.5475
  role: clutter
- name: p5
  model: ycb/mug
  on: place_table
  xy: [0.6484, 0.3468]
  yaw: 1.4444
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8956, 0.15, 0.7487]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 88
