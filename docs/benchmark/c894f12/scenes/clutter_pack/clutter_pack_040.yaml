name: clutter_pack_040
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3972, -0.4712]
  yaw: 2.498
  role: pick
- name: n1
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5487, -0.5179]
  yaw: 0.5104
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.4679, -0.3645]
  yaw: -0.923
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.3625, -0.3046]
  yaw: 1.8324
  role: clutter
- name: n4
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3516, -0.6127]
  yaw: -2.8766
  role: clutter
- name: n5
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5026, -0.4241]
  yaw: 0.8973
  role: clutter
- name: p1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5611, 0.2691]
  yaw: 2.9703
  role: clutter
- name: p2
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6705, 0.2705]
  yaw: -0.088
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.465, 0.3182]
  yaw: -0.2929
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7706, 0.3535]
  yaw: -2.35
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0359, 0.15, 0.6188]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 40
