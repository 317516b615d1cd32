name: clutter_pack_076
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4281, -0.3384]
  yaw: 2.1904
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.6008, -0.3826]
  yaw: -0.854
  role: clutter
- name: n2
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.3628, -0.4527]
  yaw: 2.6207
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3165, -0.3187]
  yaw: -0.1459
  role: clutter
- name: n4
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.4786, -0.4899]
  yaw: 2.4936
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5593, 0.4046]
  yaw: -1.017
  role: clutter
- name: p2
  model: ycb/coffee_can
  on: place_table
  xy: [0.4297, 0.3705]
  yaw: -0.7638
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.6399, 0.516]
  yaw: 0.5797
  role: clutter
- name: p4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7078, 0.4084]
  yaw: 1.0834
  role: clutter
- name: p5
  model: ycb/pitcher
  on: place_table
  xy: [0.4609, 0.5431]
  yaw: 2.1955
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9688, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 76
