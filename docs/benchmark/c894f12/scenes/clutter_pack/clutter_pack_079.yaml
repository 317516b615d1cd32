name: clutter_pack_079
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
  xy: [0.38, -0.3431]
  yaw: -0.655
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.3161, -0.4716]
  yaw: 2.6363
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4247, -0.4883]
  yaw: 1.419
  role: clutter
- name: n3
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5302, -0.3374]
  yaw: -0.3871
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.5023, 0.3894]
  yaw: -0.1318
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.6012, 0.3692]
  yaw: -1.8243
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.7436, 0.4367]
  yaw: 2.2151
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7294, 0.5931]
  yaw: -1.3806
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0104, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 79
