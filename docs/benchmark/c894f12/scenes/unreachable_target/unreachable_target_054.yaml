name: unreachable_target_054
suite: unreachable_target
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4212, -0.3872]
  yaw: 2.4806
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.943, 0.3432]
  yaw: 0.9888
  role: clutter
- name: c2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6811, 0.3763]
  yaw: 0.3287
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.8435, 0.4939]
  yaw: 0.6299
  role: clutter
- name: c4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7322, 0.6486]
  yaw: -1.446
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 54
