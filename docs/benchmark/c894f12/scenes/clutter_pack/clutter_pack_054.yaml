name: clutter_pack_054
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
  xy: [0.4706, -0.3361]
  yaw: -2.5448
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5028, -0.5077]
  yaw: 0.7672
  role: clutter
- name: n2
  model: ycb/pitcher
  on: pick_table
  xy: [0.6394, -0.4151]
  yaw: 2.3112
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.379, -0.5181]
  yaw: -0.859
  role: clutter
- name: n4
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.3249, -0.3988]
  yaw: -0.0786
  role: clutter
- name: p1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6488, 0.243]
  yaw: 1.2189
  role: clutter
- name: p2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6437, 0.4004]
  yaw: 1.0271
  role: clutter
- name: p3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.7658, 0.3414]
  yaw: 1.2469
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3802, 1.0289, 0.15, 0.6635]
  cluster: [p1, p2, p3]
cameras: default
index: 54
