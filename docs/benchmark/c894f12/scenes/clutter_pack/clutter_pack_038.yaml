name: clutter_pack_038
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
  model: ycb/mug
  on: pick_table
  xy: [0.3852, -0.4324]
  yaw: -0.864
  role: pick
- name: n1
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.3328, -0.6112]
  yaw: -3.0421
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4101, -0.2799]
  yaw: 1.5405
  role: clutter
- name: n3
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.5586, -0.3539]
  yaw: 0.1545
  role: clutter
- name: n4
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4637, -0.5791]
  yaw: 1.2724
  role: clutter
- name: p1
  model: ycb/soup_can
  on: place_table
  xy: [0.6562, 0.2319]
  yaw: 1.8202
  role: clutter
- name: p2
  model: ycb/wood_block
  on: place_table
  xy: [0.7486, 0.2928]
  yaw: 1.7659
  role: clutter
- name: p3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.85, 0.4201]
  yaw: 2.8165
  role: clutter
- name: p4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8799, 0.2538]
  yaw: 0.5474
  role: clutter
- name: p5
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.9418, 0.4671]
  yaw: 0.406
  role: clutter
- name: p6
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7494, 0.4517]
  yaw: -2.7735
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4229, 1.1, 0.15, 0.73]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 38
