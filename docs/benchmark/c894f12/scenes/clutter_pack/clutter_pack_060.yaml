name: clutter_pack_060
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4544, -0.3553]
  yaw: 1.9352
  role: pick
- name: n1
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5947, -0.4856]
  yaw: 3.0572
  role: clutter
- name: n2
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3289, -0.4088]
  yaw: 1.5098
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.3781, -0.2859]
  yaw: -0.8035
  role: clutter
- name: n4
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.5329, -0.2878]
  yaw: -2.1971
  role: clutter
- name: n5
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4091, -0.495]
  yaw: -1.9695
  role: clutter
- name: p1
  model: ycb/soup_can
  on: place_table
  xy: [0.3795, 0.6713]
  yaw: -1.7917
  role: clutter
- name: p2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.49, 0.6653]
  yaw: -1.7601
  role: clutter
- name: p3
  model: ycb/sugar_box
  on: place_table
  xy: [0.3712, 0.5626]
  yaw: 0.3248
  role: clutter
- name: p4
  model: ycb/mug
  on: place_table
  xy: [0.5203, 0.5122]
  yaw: 0.7719
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.7897, 0.2431, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 60
