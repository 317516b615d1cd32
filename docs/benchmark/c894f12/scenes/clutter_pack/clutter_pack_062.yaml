name: clutter_pack_062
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
  model: ycb/mug
  on: pick_table
  xy: [0.4759, -0.3817]
  yaw: 2.3062
  role: pick
- name: n1
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.644, -0.3752]
  yaw: 2.8839
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.3644, -0.4558]
  yaw: -0.1246
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5793, -0.544]
  yaw: 1.2602
  role: clutter
- name: n4
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.339, -0.3102]
  yaw: -0.2899
  role: clutter
- name: n5
  model: ycb/chips_can
  on: pick_table
  xy: [0.5686, -0.2958]
  yaw: 2.6878
  role: clutter
- name: p1
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5643, 0.4211]
  yaw: -1.9745
  role: clutter
- name: p2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.4556, 0.5562]
  yaw: -1.8987
  role: clutter
- name: p3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6152, 0.5894]
  yaw: -1.126
  role: clutter
- name: p4
  model: ycb/soup_can
  on: place_table
  xy: [0.6904, 0.3607]
  yaw: 0.0177
  role: clutter
- name: p5
  model: ycb/tumbler
  on: place_table
  xy: [0.6069, 0.2824]
  yaw: -0.723
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.924, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 62
