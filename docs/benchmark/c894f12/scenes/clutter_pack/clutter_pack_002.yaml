name: clutter_pack_002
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.3286, -0.5121]
  yaw: 1.8717
  role: pick
- name: n1
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.4914, -0.5483]
  yaw: 0.0951
  role: clutter
- name: n2
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.3816, -0.351]
  yaw: 0.305
  role: clutter
- name: n3
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3291, -0.6313]
  yaw: -3.112
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.3866, 0.6245]
  yaw: -1.4945
  role: clutter
- name: p2
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.5377, 0.6246]
  yaw: 2.5501
  role: clutter
- name: p3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.704, 0.6512]
  yaw: 1.9648
  role: clutter
- name: p4
  model: ycb/mug
  on: place_table
  xy: [0.8486, 0.5806]
  yaw: -1.2606
  role: clutter
- name: p5
  model: ycb/wood_block
  on: place_table
  xy: [0.721, 0.5354]
  yaw: -0.502
  role: clutter
- name: p6
  model: ycb/pitcher
  on: place_table
  xy: [0.5564, 0.4419]
  yaw: 1.5924
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.1641, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 2
