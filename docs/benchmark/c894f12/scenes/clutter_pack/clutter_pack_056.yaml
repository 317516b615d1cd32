name: clutter_pack_056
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
  xy: [0.4035, -0.3991]
  yaw: -0.826
  role: pick
- name: n1
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.5064, -0.2942]
  yaw: 2.634
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.4096, -0.517]
  yaw: 0.2035
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.5684, -0.4501]
  yaw: -1.0649
  role: clutter
- name: n4
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3302, -0.3141]
  yaw: -2.2256
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5012, 0.6049]
  yaw: 1.7838
  role: clutter
- name: p2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6549, 0.5571]
  yaw: -2.2028
  role: clutter
- name: p3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.7189, 0.6174]
  yaw: -0.5624
  role: clutter
- name: p4
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5129, 0.4735]
  yaw: 2.5635
  role: clutter
- name: p5
  model: ycb/pudding_box
  on: place_table
  xy: [0.8345, 0.5343]
  yaw: -2.8897
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0921, 0.2131, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 56
