name: clutter_pack_018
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.4909, -0.3265]
  yaw: 0.6057
  role: pick
- name: n1
  model: ycb/chips_can
  on: pick_table
  xy: [0.5997, -0.2845]
  yaw: -1.3617
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3588, -0.2951]
  yaw: 0.954
  role: clutter
- name: n3
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.3985, -0.4265]
  yaw: 0.1205
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.5284, 0.4061]
  yaw: -0.085
  role: clutter
- name: p2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6769, 0.3534]
  yaw: 0.6485
  role: clutter
- name: p3
  model: ycb/cracker_box
  on: place_table
  xy: [0.8352, 0.3721]
  yaw: -2.0531
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.9382, 0.255]
  yaw: 0.476
  role: clutter
- name: p5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.9436, 0.4779]
  yaw: -2.5972
  role: clutter
- name: p6
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.4438, 0.4871]
  yaw: -2.3028
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 18
