name: unreachable_target_028
suite: unreachable_target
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
  xy: [0.3609, -0.3105]
  yaw: 3.1293
  role: pick
- name: c1
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6736, 0.6223]
  yaw: 1.4433
  role: clutter
- name: c2
  model: ycb/softball
  on: place_table
  xy: [0.6084, 0.3903]
  yaw: -1.7497
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.4426, 0.5126]
  yaw: -1.9185
  role: clutter
- name: c4
  model: ycb/tumbler
  on: place_table
  xy: [0.9056, 0.5224]
  yaw: -0.4574
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.8553, 0.2584]
  yaw: 2.187
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 28
