name: clutter_pack_087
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
  xy: [0.424, -0.3814]
  yaw: 2.7643
  role: pick
- name: n1
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5736, -0.3602]
  yaw: 0.4855
  role: clutter
- name: n2
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5489, -0.4869]
  yaw: -2.8701
  role: clutter
- name: n3
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3171, -0.4472]
  yaw: 0.6105
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.4736, 0.619]
  yaw: -0.3625
  role: clutter
- name: p2
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6279, 0.6081]
  yaw: 0.5139
  role: clutter
- name: p3
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7565, 0.6779]
  yaw: 2.6885
  role: clutter
- name: p4
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.7475, 0.5026]
  yaw: 0.7807
  role: clutter
- name: p5
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.8034, 0.3583]
  yaw: -2.845
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0616, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 87
