name: unreachable_target_050
suite: unreachable_target
seed: 2024
level: 7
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3181, -0.359]
  yaw: 1.4397
  role: pick
- name: c1
  model: ycb/tumbler
  on: place_table
  xy: [0.8816, 0.4749]
  yaw: -0.8785
  role: clutter
- name: c2
  model: ycb/gelatin_box
  on: place_table
  xy: [0.7012, 0.6679]
  yaw: 2.3398
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.7122, 0.415]
  yaw: -2.2961
  role: clutter
- name: c4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8608, 0.2545]
  yaw: 0.5892
  role: clutter
- name: c5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5478, 0.504]
  yaw: -1.1566
  role: clutter
- name: c6
  model: ycb/cracker_box
  on: place_table
  xy: [0.3608, 0.5467]
  yaw: 1.6093
  role: clutter
- name: c7
  model: ycb/sugar_box
  on: place_table
  xy: [0.6143, 0.2593]
  yaw: -0.4259
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 50
