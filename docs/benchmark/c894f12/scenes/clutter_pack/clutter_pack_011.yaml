name: clutter_pack_011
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4901, -0.3455]
  yaw: -0.8507
  role: pick
- name: n1
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.3864, -0.4164]
  yaw: -0.8716
  role: clutter
- name: n2
  model: ycb/chips_can
  on: pick_table
  xy: [0.3083, -0.3094]
  yaw: -0.4788
  role: clutter
- name: n3
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5146, -0.5375]
  yaw: -2.4646
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.6202, 0.3598]
  yaw: -0.4625
  role: clutter
- name: p2
  model: ycb/tumbler
  on: place_table
  xy: [0.7047, 0.2218]
  yaw: 1.269
  role: clutter
- name: p3
  model: ycb/wood_block
  on: place_table
  xy: [0.5734, 0.5272]
  yaw: 0.2326
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3222, 0.9409, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 11
