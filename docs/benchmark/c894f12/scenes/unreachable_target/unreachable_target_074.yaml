name: unreachable_target_074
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.5606, -0.28]
  yaw: -3.1165
  role: pick
- name: c1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.7481, 0.596]
  yaw: 0.9449
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.5862, 0.449]
  yaw: -0.0867
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.7419, 0.3509]
  yaw: -2.8845
  role: clutter
- name: c4
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4206, 0.5577]
  yaw: -0.8329
  role: clutter
- name: c5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.9455, 0.2376]
  yaw: 2.2776
  role: clutter
- name: c6
  model: ycb/tumbler
  on: place_table
  xy: [0.5643, 0.6861]
  yaw: -0.7839
  role: clutter
- name: c7
  model: ycb/gelatin_box
  on: place_table
  xy: [0.9308, 0.4404]
  yaw: -1.0756
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 74
