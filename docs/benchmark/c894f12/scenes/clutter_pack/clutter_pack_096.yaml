name: clutter_pack_096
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
  xy: [0.4963, -0.3419]
  yaw: 1.1626
  role: pick
- name: n1
  model: ycb/coffee_can
  on: pick_table
  xy: [0.6517, -0.2703]
  yaw: 0.9725
  role: clutter
- name: n2
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4719, -0.4598]
  yaw: 3.0145
  role: clutter
- name: n3
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.3511, -0.2889]
  yaw: -2.8234
  role: clutter
- name: n4
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.62, -0.4346]
  yaw: 0.5823
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.487, 0.4481]
  yaw: 1.1232
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.5203, 0.6208]
  yaw: 1.2643
  role: clutter
- name: p3
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.3886, 0.5499]
  yaw: 2.6754
  role: clutter
- name: p4
  model: ycb/mug
  on: place_table
  xy: [0.6443, 0.628]
  yaw: 1.5963
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.886, 0.1863, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 96
